// Glue for parts files without `neighbours` (written before fracture recorded them):
// the crack surface two parts share, found from their cap faces.
#pragma once

#include <vector>

#include "shardkit/model.h"

namespace shardkit::sim::detail {

// For each part, the parts it shares cap area with and that area: the area of its cap
// triangles (the scene's interior material) that lie on a cap triangle of the other
// part facing the other way (the same plane within 1e-6 of the scene's size, the
// centroid inside). Symmetric by taking the smaller of the two sides' sums; ascending.
std::vector<std::vector<Part::Neighbour>> crack_neighbours(const PartsScene& scene);

}  // namespace shardkit::sim::detail
