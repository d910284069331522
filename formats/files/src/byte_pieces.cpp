#include "shardkit/io/byte_pieces.h"

#include <cassert>
#include <cstring>

namespace shardkit::io {

void BytePieces::add_zeros(std::size_t count) {
  static constexpr std::uint8_t kZeros[4] = {0, 0, 0, 0};
  assert(count < sizeof kZeros);
  add(kZeros, count);
}

std::size_t BytePieces::size() const {
  std::size_t n = 0;
  for (const auto& p : pieces) n += p.size();
  return n;
}

std::vector<std::uint8_t> BytePieces::joined() const {
  std::vector<std::uint8_t> out(size());
  std::size_t at = 0;
  for (const auto& p : pieces) {
    std::memcpy(out.data() + at, p.data(), p.size());
    at += p.size();
  }
  return out;
}

}  // namespace shardkit::io
