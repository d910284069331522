// float -> IEEE half, round to nearest even: the same bits as Imath::half(float)
// for every input, at several times its speed where the CPU has F16C. A 1080p
// frame's colour and normals are 14 million conversions.
#pragma once

#include <cstddef>
#include <cstdint>

namespace shardkit::io {

// out[i] = half(in[i]) as bits; in and out must not overlap.
void floats_to_halves(const float* in, std::size_t count, std::uint16_t* out);

}  // namespace shardkit::io
