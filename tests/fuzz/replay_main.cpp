// fuzz_replay TARGET PATH...: runs one target over files and the files under folders
// (sorted, so a finding names the same input every time). A path that does not exist
// is skipped with a note (../shared may be absent); exit 77 (skipped) when no input
// ran at all. A finding aborts, as under libFuzzer.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <string>
#include <vector>

#include "fuzz_target.h"

namespace shardkit::fuzz {
namespace {

std::map<std::string, TargetFunction>& targets() {
  static std::map<std::string, TargetFunction> all;
  return all;
}

std::vector<std::filesystem::path> inputs_under(const std::filesystem::path& path) {
  std::vector<std::filesystem::path> files;
  if (std::filesystem::is_regular_file(path)) return {path};
  for (const auto& entry : std::filesystem::recursive_directory_iterator(path)) {
    if (entry.is_regular_file()) files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace

bool register_target(const char* name, TargetFunction function) {
  targets()[name] = function;
  return true;
}

}  // namespace shardkit::fuzz

int main(int argc, char** argv) {
  using namespace shardkit::fuzz;
  if (argc < 2 || !targets().count(argv[1])) {
    std::fprintf(stderr, "usage: fuzz_replay TARGET PATH...\ntargets:");
    for (const auto& [name, function] : targets()) std::fprintf(stderr, " %s", name.c_str());
    std::fprintf(stderr, "\n");
    return 2;
  }
  const TargetFunction run = targets()[argv[1]];
  int ran = 0;
  for (int i = 2; i < argc; ++i) {
    if (!std::filesystem::exists(argv[i])) {
      std::printf("skipped (absent): %s\n", argv[i]);
      continue;
    }
    for (const auto& file : inputs_under(argv[i])) {
      std::ifstream in(file, std::ios::binary);
      const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      std::fprintf(stderr, "%s\n", file.string().c_str());  // the input a finding's report follows
      run(bytes.data(), bytes.size());
      ++ran;
    }
  }
  std::printf("%s: %d inputs, no finding\n", argv[1], ran);
  return ran == 0 ? 77 : 0;
}
