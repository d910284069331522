// The skeleton every tool's main() shares: the common options, one way to print an
// error and map it to an exit code, and the last-resort exception guard. A tool's
// main is then its own options and one library call:
//
//   int main(int argc, char** argv) { return cli::run_tool(kFracture, argc, argv); }
#pragma once

#include <cstdint>
#include <cstdio>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "arguments.h"
#include "shardkit/result.h"

namespace shardkit::cli {

enum class Verbosity { Quiet, Normal, Verbose };

// The options every tool takes (parsed by take_common_option).
struct CommonOptions {
  bool show_help = false, show_version = false;
  Verbosity verbosity = Verbosity::Normal;
  unsigned threads = 0;               // --threads: 0 = every hardware thread
  std::optional<std::uint64_t> seed;  // --seed
  std::string output;                 // -o / --output
  bool quiet() const { return verbosity == Verbosity::Quiet; }
  bool verbose() const { return verbosity == Verbosity::Verbose; }
};

// If the cursor's option is a common one, parses it into `common` and returns true;
// `status` then says whether its value was good.
bool take_common_option(ArgumentCursor& cursor, CommonOptions& common, Status& status);

// "unknown option -x (see TOOL --help)".
[[nodiscard]] Error unknown_option(const std::string& tool, const std::string& option);

// Exit codes, the same for every tool: 0 success, 1 a bug in our code, 2 bad usage or
// input, 3 out of memory (or another resource) for a request the input's size bounds;
// 130 and 143 after SIGINT and SIGTERM.
[[nodiscard]] int exit_code(const Error& e);

// Prints "TOOL: message" on stderr and returns the error's exit code. The tool's name
// is the process's (run_tool sets it), so library code never needs to know it.
int fail(const Error& e);
// "TOOL: warning: message".
void warn(const std::string& message);
// The running tool's name, for messages that quote it.
[[nodiscard]] const std::string& tool_name();

// Refuses to write binary data to a terminal for `-o -` (gzip does the same): the
// bytes would garble it, and the user almost surely forgot a redirection.
[[nodiscard]] Status check_binary_stdout(const std::string& output, const std::string& what);

// What run_tool needs from a tool. Command holds a CommonOptions `common`.
template <class Command>
struct ToolSpec {
  const char* name;
  std::function<Result<Command>(const std::vector<std::string>&)> parse;
  std::function<std::string()> usage;
  std::function<std::string()> version;
  std::function<int(const Command&)> run;
};

namespace detail {
void set_tool_name(const char* name);
// SIGINT and SIGTERM remove the temporary files of the outputs being written and
// exit with 130 and 143 (shardkit/io/output_set.h).
void handle_signals(const char* name);
int internal_failure(const char* what);
// Tunes glibc's allocator for a run-once batch process (tool.cpp says why).
void keep_freed_memory();
}  // namespace detail

// Parses, answers --help and --version, runs; an exception that escapes the tool's
// own guards is reported as an internal error (exit 1), never a crash.
template <class Command>
int run_tool(const ToolSpec<Command>& tool, int argc, char** argv) {
  detail::set_tool_name(tool.name);
  detail::handle_signals(tool.name);
  detail::keep_freed_memory();
  try {
    Result<Command> cmd = tool.parse({argv + 1, argv + argc});
    if (!cmd) return fail(cmd.error());
    if (cmd->common.show_help) return std::fputs(tool.usage().c_str(), stdout), 0;
    if (cmd->common.show_version) return std::fputs(tool.version().c_str(), stdout), 0;
    return tool.run(*cmd);
  } catch (const std::exception& e) {
    return detail::internal_failure(e.what());
  } catch (...) {
    return detail::internal_failure("unknown exception");
  }
}

}  // namespace shardkit::cli
