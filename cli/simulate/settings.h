// simulate's command line, parsed into typed settings. Parsing never touches files.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "shardkit/result.h"

namespace shardkit::cli {

struct SimulateCommand {
  std::string parts;           // PARTS.glb, "" = particles only
  std::string script;          // SCRIPT, "-" = standard input
  std::string output;          // -o OUT.glb, "-" = standard output
  std::string track;           // --track FILE.csv|FILE.jsonl
  std::string particle_track;  // --particle-track FILE.csv|FILE.jsonl
  std::optional<std::uint64_t> seed;
  double key_tolerance = 0;
  unsigned threads = 0;
  bool quiet = false, verbose = false, show_help = false, show_version = false;
  std::vector<std::string> arguments;  // recorded in the output's asset extras
};

// Errors are usage errors: one line, exit code 2.
Result<SimulateCommand> parse_simulate_command(const std::vector<std::string>& args);
std::string simulate_usage();
std::string simulate_version();

}  // namespace shardkit::cli
