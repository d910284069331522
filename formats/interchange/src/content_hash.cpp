#include "shardkit/io/content_hash.h"

#include <cstdio>

namespace shardkit::io {

std::string content_hash(const std::vector<std::uint8_t>& bytes) {
  std::uint64_t h = 14695981039346656037ull;  // FNV-1a offset basis
  for (std::uint8_t b : bytes) {
    h ^= b;
    h *= 1099511628211ull;  // FNV prime
  }
  char text[32];
  std::snprintf(text, sizeof text, "fnv1a64:%016llx", static_cast<unsigned long long>(h));
  return text;
}

}  // namespace shardkit::io
