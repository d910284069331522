// Encoded images as readers keep them: bytes untouched, MIME type from the magic.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace shardkit::io::detail {

// "image/png", "image/jpeg", or "" for anything else (writers embed only these two).
std::string image_mime_type(const std::vector<std::uint8_t>& bytes);

}  // namespace shardkit::io::detail
