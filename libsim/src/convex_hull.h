// The vertices of a point set's convex hull, which is what a piece touches a plane
// with.
#pragma once

#include <vector>

#include "shardkit/vec.h"

namespace shardkit::sim::detail {

// Extreme points of the set (CGAL, exact predicates), sorted by x, then y, then z.
std::vector<Vec3> convex_hull_vertices(const std::vector<Vec3>& points);

}  // namespace shardkit::sim::detail
