#include "shardkit/io/atomic_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace shardkit::io {
namespace {

Status write_all(int fd, const std::uint8_t* data, std::size_t size, const std::string& name) {
  while (size > 0) {
    ssize_t n = ::write(fd, data, size);
    if (n < 0) {
      if (errno == EINTR) continue;
      return input_error(name + ": cannot write: " + std::strerror(errno));
    }
    data += n;
    size -= static_cast<std::size_t>(n);
  }
  return {};
}

}  // namespace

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

Status write_file_atomically(const std::string& path, const std::vector<std::uint8_t>& bytes) {
  if (path == "-") return write_all(STDOUT_FILENO, bytes.data(), bytes.size(), "<stdout>");

  namespace fs = std::filesystem;
  fs::path target(path);
  fs::path dir = target.parent_path().empty() ? fs::path(".") : target.parent_path();
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    return input_error(path + ": cannot write: directory " + dir.string() + " does not exist");
  }
  // mkstemp gives a unique name in the same directory, so rename() stays atomic.
  std::string tmpl = (dir / ("." + target.filename().string() + ".tmp-XXXXXX")).string();
  int fd = ::mkstemp(tmpl.data());
  if (fd < 0) return input_error(path + ": cannot write: " + std::strerror(errno));
  Status status = write_all(fd, bytes.data(), bytes.size(), path);
  // Regular permissions (mkstemp creates 0600); honour the umask like a plain open would.
  mode_t mask = ::umask(0);
  ::umask(mask);
  ::fchmod(fd, 0666 & ~mask);
  if (::close(fd) != 0 && status.ok()) {
    status = input_error(path + ": cannot write: " + std::strerror(errno));
  }
  if (status.ok() && std::rename(tmpl.c_str(), path.c_str()) != 0) {
    status = input_error(path + ": cannot write: " + std::strerror(errno));
  }
  if (!status.ok()) std::remove(tmpl.c_str());
  return status;
}

}  // namespace shardkit::io
