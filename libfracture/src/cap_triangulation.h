// Triangulates the region bounded by closed loops in a plane with CGAL's constrained
// Delaunay triangulation. The region is the even-odd interior of the loops: a loop
// inside a loop is a hole, a loop inside a hole is an island, as deep as they nest.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "shardkit/vec.h"

namespace shardkit::fracture::detail {

struct CapTriangulation {
  // Counter-clockwise in the 2D coordinates, indices into the input points, then
  // into extra_points (index points.size() + i).
  std::vector<std::array<std::uint32_t, 3>> triangles;
  // Points CGAL had to add where two loop segments crossed (only for inputs whose
  // loops overlap after rounding). Their triangles are kept; the cap will not be
  // watertight there and the caller reports it.
  std::vector<Vec2> extra_points;
  // Distinct input points that fell on the same 2D point (a cut a hair from a
  // vertex makes two new points whose coordinates round to the same values):
  // (merged point, the point it became). The caller merges them in 3D too.
  std::vector<std::array<std::uint32_t, 2>> merged;
};

CapTriangulation triangulate_cap(const std::vector<Vec2>& points,
                                 const std::vector<std::array<std::uint32_t, 2>>& segments);

}  // namespace shardkit::fracture::detail
