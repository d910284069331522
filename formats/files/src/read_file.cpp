#include "shardkit/io/read_file.h"
#include "shardkit/guard.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <memory>
#include <new>

namespace shardkit::io {
namespace {

Result<std::vector<std::uint8_t>> read_stream(std::FILE* file, const std::string& name) {
  std::vector<std::uint8_t> bytes;
  std::uint8_t chunk[1 << 16];
  for (;;) {
    std::size_t got = std::fread(chunk, 1, sizeof chunk, file);
    bytes.insert(bytes.end(), chunk, chunk + got);
    if (got < sizeof chunk) break;
  }
  if (std::ferror(file)) return input_error(name + ": cannot read: " + std::strerror(errno));
  return bytes;
}

}  // namespace

Result<std::vector<std::uint8_t>> read_file_bytes(const std::string& path) {
  return guard(path, "reading", [&]() -> Result<std::vector<std::uint8_t>> {
    if (path == "-") return read_stream(stdin, "stdin");
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"), std::fclose);
    if (!file) return input_error(path + ": cannot open: " + std::strerror(errno));
    return read_stream(file.get(), path);
  });
}

InputLocation input_location(const std::string& path) {
  if (path == "-") return {"stdin", "."};
  std::string base_dir = std::filesystem::path(path).parent_path().string();
  return {path, base_dir.empty() ? "." : base_dir};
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

}  // namespace shardkit::io
