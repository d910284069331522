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
// The same stream, given the Adler-32 of in[0, n) (a caller that made the bytes can
// work it out for less than reading them again: see adler32_fill).
[[nodiscard]] std::size_t zlib_level1(const std::uint8_t* in, std::size_t n, std::uint32_t adler, std::uint8_t* out,
                                      std::size_t capacity, std::vector<std::uint8_t>& scratch);

// Adler-32 (RFC 1950) continued from `adler` (1 to start) over n bytes at `in`, over
// n copies of byte v, and over m copies of the byte pair (p, q). The copies in closed
// form: each byte adds itself to the sum A and A to the sum B, so n copies of v add
// n v to A and n A + v n (n + 1) / 2 to B.
[[nodiscard]] std::uint32_t adler32_bytes(std::uint32_t adler, const std::uint8_t* in, std::size_t n);
[[nodiscard]] std::uint32_t adler32_fill(std::uint32_t adler, std::uint8_t v, std::size_t n);
[[nodiscard]] std::uint32_t adler32_pairs(std::uint32_t adler, std::uint8_t p, std::uint8_t q, std::size_t m);

}  // namespace shardkit::io::detail
