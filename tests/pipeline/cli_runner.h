// Runs the real command-line tools and captures what a user would see.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace shardkit::test {

struct CliRun {
  int exit_code = -1;  // -1 when the process died on a signal
  std::string out;
  std::string err;
};

// Arguments are passed through a shell with single-quote escaping; stdin_file, when
// given, is redirected to standard input.
CliRun run_tool(const std::string& exe, const std::vector<std::string>& args, const std::string& stdin_file = "");
// The same, started in the working directory cwd.
CliRun run_tool_in(const std::string& cwd, const std::string& exe, const std::vector<std::string>& args);
// The same, with standard output a terminal (a pseudo-terminal from script(1)); the
// terminal's text comes back in `out`.
CliRun run_tool_on_terminal(const std::string& exe, const std::vector<std::string>& args);
inline CliRun run_fracture(const std::vector<std::string>& args, const std::string& stdin_file = "") {
  return run_tool(SHARDKIT_FRACTURE_EXE, args, stdin_file);
}
inline CliRun run_simulate(const std::vector<std::string>& args, const std::string& stdin_file = "") {
  return run_tool(SHARDKIT_SIMULATE_EXE, args, stdin_file);
}
inline CliRun run_render(const std::vector<std::string>& args, const std::string& stdin_file = "") {
  return run_tool(SHARDKIT_RENDER_EXE, args, stdin_file);
}

// The demo ring (examples/data/ring.obj) cut into eight arcs by the demo's planes:
// made once per test process, the input of the simulate and render tests.
const std::string& ring_parts();

std::string read_text(const std::string& path);
// A GLB's JSON chunk, parsed (null when the bytes are not a GLB).
nlohmann::json glb_json(const std::string& bytes);
void write_text(const std::string& path, const std::string& text);
bool file_exists(const std::string& path);
// The names of dir's entries, sorted (temporary files included).
std::vector<std::string> list_dir(const std::string& dir);

}  // namespace shardkit::test
