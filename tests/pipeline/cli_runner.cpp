#include "cli_runner.h"

#include <cstring>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "gltf_validator.h"

namespace shardkit::test {
namespace {

std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

nlohmann::json glb_json(const std::string& bytes) {
  // GLB: 12-byte header, then the JSON chunk (length, type, data).
  if (bytes.size() < 20 || bytes.compare(0, 4, "glTF") != 0) return {};
  std::uint32_t length;
  std::memcpy(&length, bytes.data() + 12, 4);
  return nlohmann::json::parse(bytes.substr(20, length));
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

bool file_exists(const std::string& path) { return std::filesystem::exists(path); }

std::vector<std::string> list_dir(const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

namespace {

// Runs a shell command line with stdout and stderr captured into files beside the
// test outputs, then reads them back.
CliRun run_shell(const std::string& command_line, const std::string& stdin_redirect) {
  static int counter = 0;
  const std::string dir = std::filesystem::path(SHARDKIT_TEST_OUTPUT_DIR).string();
  std::filesystem::create_directories(dir);
  const std::string base = dir + "/cli_run_" + std::to_string(::getpid()) + "_" + std::to_string(counter++);
  std::string command = command_line + " " + stdin_redirect;
  command += " > " + quote(base + ".out") + " 2> " + quote(base + ".err");
  int status = std::system(command.c_str());
  CliRun run;
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  // The shell reports a signal as 128 + n.
  if (run.exit_code > 128) run.exit_code = -1;
  run.out = read_text(base + ".out");
  run.err = read_text(base + ".err");
  std::filesystem::remove(base + ".out");
  std::filesystem::remove(base + ".err");
  return run;
}

std::string command_for(const std::string& exe, const std::vector<std::string>& args) {
  std::string command = quote(exe);
  for (const std::string& a : args) command += " " + quote(a);
  return command;
}

}  // namespace

const std::string& ring_parts() {
  static const std::string path = [] {
    const std::string glb = process_output_dir("Pipeline.RingParts") + "/ring_parts.glb";
    CliRun run = run_fracture({std::string(SHARDKIT_EXAMPLES_DIR) + "/data/ring.obj", "-o", glb, "--plane",
                               "0,0,1,-0.1", "--plane", "1,0,0,-0.3", "--plane", "0,1,0,0.2", "-q"});
    if (run.exit_code != 0) std::fprintf(stderr, "fracture of the demo ring failed: %s\n", run.err.c_str());
    return glb;
  }();
  return path;
}

CliRun run_tool(const std::string& exe, const std::vector<std::string>& args, const std::string& stdin_file) {
  return run_shell(command_for(exe, args), stdin_file.empty() ? "< /dev/null" : "< " + quote(stdin_file));
}

CliRun run_tool_in(const std::string& cwd, const std::string& exe, const std::vector<std::string>& args) {
  return run_shell("cd " + quote(cwd) + " && " + command_for(exe, args), "< /dev/null");
}

CliRun run_tool_on_terminal(const std::string& exe, const std::vector<std::string>& args) {
  // script -e returns the command's exit code; the tool's stderr goes to the terminal too.
  return run_shell("script -qec " + quote(command_for(exe, args)) + " /dev/null", "< /dev/null");
}

}  // namespace shardkit::test
