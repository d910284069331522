// Seed points for `fracture --points`: a text file of "x y z" lines (blank lines and
// '#' comments allowed, commas or whitespace between numbers), or a PLY point cloud
// (its vertices; faces, if any, are ignored). Errors name the file, with
// line:column for text.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "shardkit/model.h"
#include "shardkit/result.h"

namespace shardkit::io {

Result<std::vector<Vec3>> read_seed_points(const std::vector<std::uint8_t>& bytes, const std::string& display_name);

}  // namespace shardkit::io
