#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace shardkit::io {

// FNV-1a 64-bit digest as "fnv1a64:<16 hex digits>". Identifies an input in the
// output's extras; it is not a cryptographic hash.
std::string content_hash(const std::vector<std::uint8_t>& bytes);

}  // namespace shardkit::io
