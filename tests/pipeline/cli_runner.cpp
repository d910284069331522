#include "cli_runner.h"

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

CliRun run_tool(const std::string& exe, const std::vector<std::string>& args, const std::string& stdin_file) {
  static int counter = 0;
  const std::string dir = std::filesystem::path(SHARDKIT_TEST_OUTPUT_DIR).string();
  std::filesystem::create_directories(dir);
  const std::string base = dir + "/cli_run_" + std::to_string(::getpid()) + "_" + std::to_string(counter++);
  std::string command = quote(exe);
  for (const std::string& a : args) command += " " + quote(a);
  if (!stdin_file.empty()) command += " < " + quote(stdin_file);
  else command += " < /dev/null";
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

}  // namespace shardkit::test
