#include "zlib_level1.h"

#include <isa-l/igzip_lib.h>

namespace shardkit::io::detail {

std::vector<std::uint8_t> zlib_level1_scratch() { return std::vector<std::uint8_t>(ISAL_DEF_LVL1_DEFAULT); }

namespace {

constexpr std::uint64_t kAdlerBase = 65521;  // the largest prime below 2^16

std::uint32_t adler_of(std::uint64_t a, std::uint64_t b) {
  return std::uint32_t(((b % kAdlerBase) << 16) | (a % kAdlerBase));
}

}  // namespace

std::uint32_t adler32_bytes(std::uint32_t adler, const std::uint8_t* in, std::size_t n) {
  return isal_adler32(adler, in, n);
}

std::uint32_t adler32_fill(std::uint32_t adler, std::uint8_t v, std::size_t n) {
  const std::uint64_t a = adler & 0xffff, b = adler >> 16, count = n % kAdlerBase;
  // n (n + 1) / 2 taken apart mod the base: the product of two numbers below 2^16
  // and a byte stays far below 2^64.
  const std::uint64_t triangle = (n % 2 == 0 ? (n / 2) % kAdlerBase * ((n + 1) % kAdlerBase)
                                             : n % kAdlerBase * (((n + 1) / 2) % kAdlerBase)) % kAdlerBase;
  return adler_of(a + count * v, b + count * a + v * triangle);
}

// A pair (p, q) adds p + q to A and 2 A + 2 p + q to B; pair k of m finds A grown
// by k (p + q), so m pairs add 2 m A + (p + q) m (m - 1) + m (2 p + q) to B.
std::uint32_t adler32_pairs(std::uint32_t adler, std::uint8_t p, std::uint8_t q, std::size_t m) {
  const std::uint64_t a = adler & 0xffff, b = adler >> 16, count = m % kAdlerBase;
  const std::uint64_t s = std::uint64_t(p) + q, pairs_below = (m == 0 ? 0 : (m - 1) % kAdlerBase);
  const std::uint64_t grown = count * pairs_below % kAdlerBase * s;
  return adler_of(a + count * s, b + 2 * count * a + grown + count * (2 * std::uint64_t(p) + q));
}

std::size_t zlib_level1(const std::uint8_t* in, std::size_t n, std::uint8_t* out, std::size_t capacity,
                        std::vector<std::uint8_t>& scratch) {
  return zlib_level1(in, n, adler32_bytes(1, in, n), out, capacity, scratch);
}

// igzip's raw deflate between the 2-byte header and the 4-byte Adler-32 it writes in
// zlib mode (78 01, as igzip's own: a 32 KB window, the fastest level), so that the
// checksum is not computed again.
std::size_t zlib_level1(const std::uint8_t* in, std::size_t n, std::uint32_t adler, std::uint8_t* out,
                        std::size_t capacity, std::vector<std::uint8_t>& scratch) {
  constexpr std::size_t kHeader = 2, kTrailer = 4;
  if (capacity <= kHeader + kTrailer) return 0;
  // Every field zero first: isal_deflate_stateless_init (ISA-L 2.30) leaves hist_bits,
  // the window, as the memory held it, and the bytes then depended on the stack.
  isal_zstream s{};
  isal_deflate_stateless_init(&s);
  s.level = 1;  // ISA-L's fastest with a match finder (level 0 finds fewer matches, no faster on frames)
  s.level_buf = scratch.data();
  s.level_buf_size = static_cast<std::uint32_t>(scratch.size());
  s.gzip_flag = IGZIP_DEFLATE;
  s.next_in = const_cast<std::uint8_t*>(in);  // igzip does not write its input
  s.avail_in = static_cast<std::uint32_t>(n);
  s.next_out = out + kHeader;
  s.avail_out = static_cast<std::uint32_t>(capacity - kHeader - kTrailer);
  s.end_of_stream = 1;
  s.flush = NO_FLUSH;
  if (isal_deflate_stateless(&s) != COMP_OK) return 0;  // STATELESS_OVERFLOW: it does not fit
  out[0] = 0x78, out[1] = 0x01;
  std::uint8_t* trailer = out + kHeader + s.total_out;
  for (int k = 0; k < 4; ++k) trailer[k] = std::uint8_t(adler >> (24 - 8 * k));  // big-endian
  return kHeader + s.total_out + kTrailer;
}

}  // namespace shardkit::io::detail
