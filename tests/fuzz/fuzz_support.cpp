#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "fuzz_target.h"

namespace shardkit::fuzz {

void fail(std::string_view what) {
  std::fprintf(stderr, "fuzz finding: %.*s\n", static_cast<int>(what.size()), what.data());
  std::abort();
}

void require_clean_error(const Error& error, std::string_view display_name) {
  if (error.kind == ErrorKind::Internal) fail("internal error (exit 1) on an input: " + error.message);
  const std::string prefix = std::string(display_name) + ":";
  if (error.message.rfind(prefix, 0) != 0 && error.message.rfind(std::string(display_name) + " ", 0) != 0)
    fail("the message does not start with the input's name: " + error.message);
}

namespace {

// One folder per process for side files, removed at exit. The name lives on the heap
// for the whole process: the exit handler runs after static destructors would have
// freed a static string.
const std::string& side_folder() {
  static const std::string* folder = [] {
    auto* name = new std::string((std::filesystem::temp_directory_path() / "shardkit-fuzz-XXXXXX").string());
    if (!mkdtemp(name->data())) fail("cannot create a temporary folder");
    std::atexit([] { std::error_code ignored; std::filesystem::remove_all(side_folder(), ignored); });
    return name;
  }();
  return *folder;
}

}  // namespace

SplitInput split_side_file(const std::uint8_t* data, std::size_t size, const std::string& side_file_name) {
  const std::string_view whole(reinterpret_cast<const char*>(data), size);
  const std::size_t marker = whole.find(kSideFileMarker);
  SplitInput split;
  split.base_dir = side_folder();
  const std::filesystem::path side = std::filesystem::path(split.base_dir) / side_file_name;
  if (marker == std::string_view::npos) {
    split.main.assign(data, data + size);
    std::error_code ignored;
    std::filesystem::remove(side, ignored);  // no side file this time
    return split;
  }
  split.main.assign(data, data + marker);
  const std::string_view rest = whole.substr(marker + kSideFileMarker.size());
  std::ofstream(side, std::ios::binary).write(rest.data(), static_cast<std::streamsize>(rest.size()));
  return split;
}

}  // namespace shardkit::fuzz
