// Encoded images as readers keep them: bytes untouched, MIME type from the magic.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace shardkit::io::detail {

// "image/png", "image/jpeg", or "" for anything else (writers embed only these two).
std::string image_mime_type(const std::vector<std::uint8_t>& bytes);

// Reads a whole file; false with errno's text in `why` when it cannot.
bool read_whole_file(const std::string& path, std::vector<std::uint8_t>& out, std::string& why);

}  // namespace shardkit::io::detail
