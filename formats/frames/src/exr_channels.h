// The channels of a frame's EXR (the layout in shardkit/io/exr.h), as plain sources
// that either writer reads: OpenEXR's C++ writer (exr.cpp) and the ZIP writer over its
// core API (exr_zip.cpp).
#pragma once

#include <cstddef>
#include <array>
#include <cstdint>
#include <vector>

#include "shardkit/image.h"

namespace shardkit::io::detail {

enum class ExrSample { Half, Float, Uint };  // 2, 4 and 4 bytes a sample

struct ExrChannel {
  const char* name;
  ExrSample sample;
  const std::uint8_t* first;  // pixel (0, 0); rows follow one another
  std::size_t pixel_stride;   // bytes from a pixel to the next
};

[[nodiscard]] inline std::size_t sample_bytes(ExrSample s) { return s == ExrSample::Half ? 2 : 4; }

// The frame's channels in the order they are added (each writer sorts them by name, as
// OpenEXR stores them). The half and derived arrays live here; the rest point into
// the FrameImage, which must outlive this.
struct ExrChannels {
  std::vector<ExrChannel> list;
  std::vector<std::uint16_t> rgba, normal;  // rounded to half
  std::vector<float> backward;              // Nuke's backward.u/v: -Vector.X, -Vector.Y
};

[[nodiscard]] ExrChannels frame_channels(const FrameImage& image);

// FrameImage matrices are column-vector (p' = M p), row-major; the file's are Imath's
// row-vector ones (p' = p M), so it holds the transpose, row-major, in float.
[[nodiscard]] inline std::array<float, 16> file_matrix(const std::array<double, 16>& m) {
  std::array<float, 16> out{};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) out[i * 4 + j] = static_cast<float>(m[j * 4 + i]);
  return out;
}

}  // namespace shardkit::io::detail
