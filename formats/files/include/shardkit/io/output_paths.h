// The outputs a command line names, checked against each other and against its
// inputs before any work: the tester's `fracture -o x.glb --report x.glb` left the
// report where the GLB should be.
#pragma once

#include <string>
#include <vector>

#include "shardkit/result.h"

namespace shardkit::io {

// A file named on the command line, with what named it, for messages: an option
// ("-o", "--report") or, for an input, its role ("the input PARTS").
struct NamedPath {
  std::string what;
  std::string path;
};

// One input error when an output is the same file as an earlier output or as an
// input: the same spelling, another spelling of it (./x, a/../x, a symlink to it),
// or, for files that exist, the same file under another name (a hard link). "-"
// (standard input or output) and "" are left out. Touches no file.
Status check_distinct_files(const std::vector<NamedPath>& outputs, const std::vector<NamedPath>& inputs);

// check_output_path (atomic_file.h) for every output, then check_distinct_files: what
// a tool whose outputs go to existing folders checks before it starts.
Status check_outputs(const std::vector<NamedPath>& outputs, const std::vector<NamedPath>& inputs);

}  // namespace shardkit::io
