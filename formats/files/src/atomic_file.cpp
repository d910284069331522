#include "shardkit/io/atomic_file.h"

#include <filesystem>
#include <string>

#include "shardkit/io/output_set.h"

namespace shardkit::io {

Status check_output_path(const std::string& path) {
  if (path.empty() || path == "-") return {};
  namespace fs = std::filesystem;
  fs::path target(path);
  fs::path dir = target.parent_path().empty() ? fs::path(".") : target.parent_path();
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    return input_error(path + ": cannot write: directory " + dir.string() + " does not exist");
  if (fs::is_directory(target, ec)) return input_error(path + ": cannot write: it is a directory");
  return {};
}

Status write_file_atomically(const std::string& path, std::string_view text) {
  std::vector<std::uint8_t> bytes(text.begin(), text.end());
  return write_file_atomically(path, bytes);
}

// A set of one: the same temporary file, rename and signal handling as several.
Status write_file_atomically(const std::string& path, const std::vector<std::uint8_t>& bytes) {
  return write_alone([&](OutputSet& set) { return set.stage(path, bytes); });
}

}  // namespace shardkit::io
