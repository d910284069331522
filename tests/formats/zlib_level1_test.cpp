// The Adler-32 the ZIP writer works out from the runs it makes, against the checksum
// of the bytes themselves, and the zlib stream given it against the one that reads
// its input again.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include <zlib.h>

#include "zlib_level1.h"  // white-box: formats/frames/src

namespace shardkit::io::detail {
namespace {

// The counts cross the modulus (65521) and its square's neighbourhood, where a sum
// or a product taken in too few bits would wrap.
constexpr std::size_t kCounts[] = {0, 1, 2, 3, 255, 5552, 65520, 65521, 65522, 131043, 400001};

TEST(Adler32, CopiesOfAByteAsTheBytesGiveIt) {
  for (std::uint32_t start : {1u, 0x12345678u % 65521u | (60000u << 16), 0xfff0fff0u})
    for (std::uint8_t v : {std::uint8_t(0), std::uint8_t(128), std::uint8_t(255)})
      for (std::size_t n : kCounts) {
        const std::vector<std::uint8_t> bytes(n, v);
        EXPECT_EQ(adler32_fill(start, v, n), adler32_bytes(start, bytes.data(), n)) << int(v) << " x " << n;
      }
}

TEST(Adler32, CopiesOfAPairAsTheBytesGiveThem) {
  for (std::uint32_t start : {1u, 0xfff0fff0u})
    for (auto [p, q] : {std::pair<std::uint8_t, std::uint8_t>{0, 255}, {255, 1}, {128, 128}, {7, 200}})
      for (std::size_t m : kCounts) {
        std::vector<std::uint8_t> bytes;
        for (std::size_t k = 0; k < m; ++k) bytes.insert(bytes.end(), {p, q});
        EXPECT_EQ(adler32_pairs(start, p, q, m), adler32_bytes(start, bytes.data(), bytes.size()))
            << int(p) << "," << int(q) << " x " << m;
      }
}

// zlib inflates the stream and checks its Adler-32: the given one, written by hand
// after igzip's raw deflate, must be right, and so must the header.
TEST(ZlibLevel1, ZlibReadsTheStreamBack) {
  std::vector<std::uint8_t> in(300000);
  for (std::size_t i = 0; i < in.size(); ++i) in[i] = std::uint8_t(i % 1000 < 600 ? 128 : (i * 2654435761u) >> 24);
  std::vector<std::uint8_t> scratch = zlib_level1_scratch(), stream(in.size());
  const std::size_t n = zlib_level1(in.data(), in.size(), stream.data(), stream.size(), scratch);
  ASSERT_GT(n, 6u);
  std::vector<std::uint8_t> back(in.size());
  uLongf size = uLongf(back.size());
  ASSERT_EQ(uncompress(back.data(), &size, stream.data(), uLong(n)), Z_OK);
  EXPECT_EQ(size, in.size());
  EXPECT_EQ(back, in);
  stream[n - 1] ^= 1;  // a wrong checksum is caught: the test reads it
  size = uLongf(back.size());
  EXPECT_EQ(uncompress(back.data(), &size, stream.data(), uLong(n)), Z_DATA_ERROR);
  EXPECT_EQ(zlib_level1(in.data(), in.size(), stream.data(), 7, scratch), 0u) << "too small a buffer";
}

}  // namespace
}  // namespace shardkit::io::detail
