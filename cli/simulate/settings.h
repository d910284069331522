// simulate's command line, parsed into typed settings. Parsing never touches files.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "shardkit/result.h"
#include "tool.h"

namespace shardkit::cli {

struct SimulateCommand {
  CommonOptions common;        // -o OUT.glb ("-" = standard output); --seed overrides the script's
  std::string parts;           // PARTS.glb, "" = particles only
  std::string script;          // SCRIPT, "-" = standard input
  std::string track;           // --track FILE.csv|FILE.jsonl
  std::string particle_track;  // --particle-track FILE.csv|FILE.jsonl
  double key_tolerance = 0;
  std::vector<std::string> recorded;  // the options that shape the output, for its provenance
};

// Errors are usage errors: one line, exit code 2.
Result<SimulateCommand> parse_simulate_command(const std::vector<std::string>& args);
std::string simulate_usage();
std::string simulate_version();

}  // namespace shardkit::cli
