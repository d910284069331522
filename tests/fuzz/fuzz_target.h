// One fuzz target: a function of the input's bytes that must return without a crash,
// an internal error (exit 1 material) or a broken invariant. The same source builds
// two ways (tests/fuzz/CMakeLists.txt):
// - with clang's -fsanitize=fuzzer (SHARDKIT_FUZZ=ON), SHARDKIT_FUZZ_TARGET defines
//   libFuzzer's LLVMFuzzerTestOneInput, one executable per target (`make fuzz`);
// - in the normal build it registers the function by name in one replay executable,
//   which the suite runs over the committed regression inputs (fuzz_replay.<target>).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "shardkit/result.h"

namespace shardkit::fuzz {

using TargetFunction = void (*)(const std::uint8_t* data, std::size_t size);

// Replay build only: remembers a target under its name (a static initialiser calls it).
bool register_target(const char* name, TargetFunction function);

// Prints what broke, with the target's context, and aborts: a finding.
[[noreturn]] void fail(std::string_view what);

inline void require(bool condition, std::string_view what) {
  if (!condition) fail(what);
}

// The rules every failure obeys: an input or resource error (never internal), whose
// message starts with the input's display name.
void require_clean_error(const Error& error, std::string_view display_name);

// A target whose format names side files (an OBJ's MTL, a .gltf's .bin) takes one input
// as "MAIN" SIDE_FILE_MARKER "SIDE": the side part is written as side_file_name in a
// folder of this process's own, which the reader gets as its base folder.
inline constexpr std::string_view kSideFileMarker = "\n#shardkit-fuzz-side-file\n";
struct SplitInput {
  std::vector<std::uint8_t> main;
  std::string base_dir;  // where the side file (if any) was written
};
SplitInput split_side_file(const std::uint8_t* data, std::size_t size, const std::string& side_file_name);

}  // namespace shardkit::fuzz

#ifdef SHARDKIT_LIBFUZZER
#define SHARDKIT_FUZZ_TARGET(name)                                                        \
  static void fuzz_##name(const std::uint8_t* data, std::size_t size);                    \
  extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {     \
    fuzz_##name(data, size);                                                              \
    return 0;                                                                             \
  }                                                                                       \
  static void fuzz_##name(const std::uint8_t* data, std::size_t size)
#else
#define SHARDKIT_FUZZ_TARGET(name)                                                        \
  static void fuzz_##name(const std::uint8_t* data, std::size_t size);                    \
  [[maybe_unused]] static const bool registered_##name =                                  \
      shardkit::fuzz::register_target(#name, fuzz_##name);                                \
  static void fuzz_##name(const std::uint8_t* data, std::size_t size)
#endif
