// fracture's command line, parsed into typed settings. Parsing never touches files.
#pragma once

#include <string>
#include <vector>

#include "shardkit/fracture/fracture.h"
#include "shardkit/result.h"

namespace shardkit::cli {

enum class Verbosity { Quiet, Normal, Verbose };

struct FractureCommand {
  std::string input;          // path or "-"
  std::string input_format;   // --format, empty = from extension / content
  std::string output;         // -o; .glb or .gltf, "-" = GLB on stdout
  std::string report;         // --report, "" = none, "-" = stdout
  std::uint64_t seed = 0;     // --seed: plane cuts use no randomness; recorded for the pipeline
  Verbosity verbosity = Verbosity::Normal;
  bool show_help = false;
  bool show_version = false;
  fracture::FractureSettings fracture;
  std::vector<std::string> arguments;  // recorded in the output's asset extras (no -q/-v/--threads)
};

// Errors are usage errors: one line, exit code 2.
Result<FractureCommand> parse_fracture_command(const std::vector<std::string>& args);

std::string fracture_usage();
std::string fracture_version();

}  // namespace shardkit::cli
