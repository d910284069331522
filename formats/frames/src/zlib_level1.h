// One zlib stream by ISA-L's igzip at level 1: the deflate of the EXR's ZIP blocks
// (exr_zip.cpp) and of the PNG previews' image data (png_preview.cpp).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace shardkit::io::detail {

// Scratch igzip's level 1 needs (its hash table and tokens); keep one per thread, so
// that its pages are mapped once.
[[nodiscard]] std::vector<std::uint8_t> zlib_level1_scratch();

// The zlib stream of in[0, n) into out[0, capacity), its size; 0 when it does not fit.
// The bytes depend on the input only, never on the scratch's or the stack's contents.
[[nodiscard]] std::size_t zlib_level1(const std::uint8_t* in, std::size_t n, std::uint8_t* out, std::size_t capacity,
                                      std::vector<std::uint8_t>& scratch);

}  // namespace shardkit::io::detail
