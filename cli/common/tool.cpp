#include "tool.h"

#include "shardkit/io/output_set.h"

#include <malloc.h>
#include <unistd.h>

#include <cstdio>

namespace shardkit::cli {
namespace {

std::string& name_slot() {
  static std::string name = "shardkit";
  return name;
}

}  // namespace

namespace detail {

void set_tool_name(const char* name) { name_slot() = name; }

void handle_signals(const char* name) { io::remove_temporary_files_on_signals(name); }

// The tools free and allocate hundreds of megabytes from phase to phase (a cut's work
// meshes, then the parts' buffers for the GLB). By default glibc gives freed memory
// back to the kernel at once and serves big blocks with fresh mmaps, so every phase
// faults its memory in again: about 0.7 ms a megabyte on the measured machine, a
// tenth of fracture's writing of 10,689 parts. A process that runs once and exits
// keeps what it freed for its next phase instead; its peak use is unchanged.
void keep_freed_memory() {
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  mallopt(M_MMAP_THRESHOLD, 32 << 20);  // glibc's largest (HEAP_MAX_SIZE / 2 on 64-bit)
  mallopt(M_TOP_PAD, 64 << 20);
}

int internal_failure(const char* what) {
  std::fprintf(stderr, "%s: internal error: %s\n", name_slot().c_str(), what);
  return 1;
}

}  // namespace detail

const std::string& tool_name() { return name_slot(); }

bool take_common_option(ArgumentCursor& cursor, CommonOptions& common, Status& status) {
  const std::string& arg = cursor.option();
  auto take = [&](auto&& parse_and_store) { status = cursor.take(parse_and_store); };
  if (arg == "-h" || arg == "--help") common.show_help = true;
  else if (arg == "--version") common.show_version = true;
  else if (arg == "-q" || arg == "--quiet") common.verbosity = Verbosity::Quiet;
  else if (arg == "-v" || arg == "--verbose") common.verbosity = Verbosity::Verbose;
  else if (arg == "-o" || arg == "--output") status = cursor.take_text(common.output);
  else if (arg == "--threads")
    take([&](const std::string& v) { return store(parse_unsigned<unsigned>(v, arg), common.threads); });
  else if (arg == "--seed")
    take([&](const std::string& v) {
      Result<std::uint64_t> seed = parse_unsigned<std::uint64_t>(v, arg);
      if (seed) common.seed = *seed;
      return seed ? Status() : Status(seed.error());
    });
  else return false;
  return true;
}

Error unknown_option(const std::string& tool, const std::string& option) {
  return input_error("unknown option " + option + " (see " + tool + " --help)");
}

int exit_code(const Error& e) {
  switch (e.kind) {
    case ErrorKind::Input: return 2;
    case ErrorKind::Resource: return 3;
    case ErrorKind::Internal: break;
  }
  return 1;
}

int fail(const Error& e) {
  std::fprintf(stderr, "%s: %s\n", tool_name().c_str(), e.message.c_str());
  return exit_code(e);
}

void warn(const std::string& message) {
  std::fprintf(stderr, "%s: warning: %s\n", tool_name().c_str(), message.c_str());
}

Status check_binary_stdout(const std::string& output, const std::string& what) {
  if (output != "-" || !::isatty(STDOUT_FILENO)) return {};
  return input_error("-o -: refusing to write " + what +
                     " to a terminal; redirect standard output to a file or a pipe");
}

}  // namespace shardkit::cli
