// Exact geometric predicates, from CGAL's filtered kernel: the answers are the signs
// of the real-number expressions, whatever the scale of the coordinates. This is what
// lets cutting work without an epsilon.
#pragma once

#include "shardkit/parallel.h"

#include <cstdint>
#include <vector>

#include "shardkit/fracture/fracture.h"
#include "shardkit/vec.h"

namespace shardkit::fracture::detail {

// sign(a*x + b*y + c*z + d) for each point: -1, 0 or +1.
// `parallel` splits large point sets into fixed blocks (each point's sign is exact).
void classify_points(const Plane& plane, const std::vector<Vec3>& points, std::vector<std::int8_t>& signs,
                     const Parallel& parallel = Parallel(1));

// True when the two planes are the same set of points (either orientation).
bool same_plane(const Plane& p, const Plane& q);

}  // namespace shardkit::fracture::detail
