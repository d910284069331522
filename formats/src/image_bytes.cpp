#include "image_bytes.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>

namespace shardkit::io::detail {

std::string image_mime_type(const std::vector<std::uint8_t>& b) {
  static const std::uint8_t png[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (b.size() >= 8 && std::memcmp(b.data(), png, 8) == 0) return "image/png";
  if (b.size() >= 3 && b[0] == 0xff && b[1] == 0xd8 && b[2] == 0xff) return "image/jpeg";
  return "";
}

bool read_whole_file(const std::string& path, std::vector<std::uint8_t>& out, std::string& why) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"),
                                                       std::fclose);
  if (!file) {
    why = std::strerror(errno);
    return false;
  }
  out.clear();
  std::uint8_t chunk[1 << 16];
  std::size_t got;
  while ((got = std::fread(chunk, 1, sizeof chunk, file.get())) > 0) {
    out.insert(out.end(), chunk, chunk + got);
  }
  if (std::ferror(file.get())) {
    why = std::strerror(errno);
    return false;
  }
  return true;
}

}  // namespace shardkit::io::detail
