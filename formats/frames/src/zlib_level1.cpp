#include "zlib_level1.h"

#include <isa-l/igzip_lib.h>

namespace shardkit::io::detail {

std::vector<std::uint8_t> zlib_level1_scratch() { return std::vector<std::uint8_t>(ISAL_DEF_LVL1_DEFAULT); }

std::size_t zlib_level1(const std::uint8_t* in, std::size_t n, std::uint8_t* out, std::size_t capacity,
                        std::vector<std::uint8_t>& scratch) {
  // Every field zero first: isal_deflate_stateless_init (ISA-L 2.30) leaves hist_bits,
  // the window, as the memory held it, and the bytes then depended on the stack.
  isal_zstream s{};
  isal_deflate_stateless_init(&s);
  s.level = 1;  // ISA-L's fastest with a match finder (level 0 finds fewer matches, no faster on frames)
  s.level_buf = scratch.data();
  s.level_buf_size = static_cast<std::uint32_t>(scratch.size());
  s.gzip_flag = IGZIP_ZLIB;
  s.next_in = const_cast<std::uint8_t*>(in);  // igzip does not write its input
  s.avail_in = static_cast<std::uint32_t>(n);
  s.next_out = out;
  s.avail_out = static_cast<std::uint32_t>(capacity);
  s.end_of_stream = 1;
  s.flush = NO_FLUSH;
  if (isal_deflate_stateless(&s) != COMP_OK) return 0;  // STATELESS_OVERFLOW: it does not fit
  return s.total_out;
}

}  // namespace shardkit::io::detail
