// fracture's command line, parsed into typed settings. Parsing never touches files.
#pragma once

#include <string>
#include <vector>

#include "shardkit/fracture/fracture.h"
#include "shardkit/result.h"
#include "tool.h"

namespace shardkit::cli {

struct FractureCommand {
  CommonOptions common;       // -o: .glb or .gltf, "-" = GLB on stdout; --seed: recorded, planes use none
  std::string input;          // path or "-"
  std::string input_format;   // --format, empty = from extension / content
  std::string report;         // --report, "" = none, "-" = stdout
  std::string side_files;     // --side-files: where .mtl, textures, .bin are read; "" = beside the input
  std::string points_file;    // --points: read by main (parsing never touches files)
  bool has_impact = false, has_radius = false;  // each needs the other
  std::size_t levels = 0;                        // --levels (0: not given)
  std::vector<std::size_t> level_counts;         // --level-counts as given
  fracture::FractureSettings fracture;
  std::vector<std::string> recorded;  // the options that shape the output, for its provenance
};

// Errors are usage errors: one line, exit code 2.
Result<FractureCommand> parse_fracture_command(const std::vector<std::string>& args);

std::string fracture_usage();
std::string fracture_version();

}  // namespace shardkit::cli
