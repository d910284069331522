// Triangulates the region bounded by closed, directed loops in a plane with CGAL's
// constrained Delaunay triangulation.
//
// The cap is the 2-chain whose boundary is the loops: each region of the
// arrangement appears winding-number times, oriented by the winding's sign. For
// loops that do not cross (every valid solid) this is the usual region: a loop
// inside a loop is a hole, one inside that an island, as deep as they nest. For the
// crossing loops of a self-intersecting mesh it is still exactly bounded by the
// loops, so the part stays closed and its volume is conserved.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "shardkit/vec.h"

namespace shardkit::fracture::detail {

struct CapTriangulation {
  // Index triples into the input points, then into extra_points (index
  // points.size() + i). Each contains the loop segments in their given direction.
  std::vector<std::array<std::uint32_t, 3>> triangles;
  // Points CGAL added where two segments crossed (self-intersecting inputs only).
  std::vector<Vec2> extra_points;
  // Distinct input points that fell on the same 2D point (a cut a hair from a vertex
  // makes two new points whose coordinates round alike): (point, the point it became).
  std::vector<std::array<std::uint32_t, 2>> merged;
  // Segments that now pass through other points (crossings, or a point exactly on
  // the segment): the caller splits the surface edge the same way.
  struct SplitSegment {
    std::uint32_t from, to;
    std::vector<std::uint32_t> inner;  // in order from `from` to `to`
  };
  std::vector<SplitSegment> split_segments;
};

CapTriangulation triangulate_cap(const std::vector<Vec2>& points,
                                 const std::vector<std::array<std::uint32_t, 2>>& segments);

}  // namespace shardkit::fracture::detail
