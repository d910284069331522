// Mesh triangles clipped to Voronoi cells with exact predicates (CGAL's lazy exact
// kernel): Sutherland-Hodgman clipping of each triangle by the bisector planes of its
// cell's neighbours (Sutherland & Hodgman 1974), starting from the cells of its
// corners and spreading only across faces the triangle reaches.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "point_key.h"
#include "voronoi_complex.h"
#include "work_mesh.h"

namespace shardkit::fracture::detail {

// Triangle `triangle` inside cell `cell`: a convex polygon, counter-clockwise like
// the triangle. support[k] names the line its edge k (points[k] to points[k+1]) lies
// on: >= 0 the bisector of the cell and seed support[k] (a cut edge on that face),
// < 0 the triangle's own edge -1 - support[k].
struct ClipPiece {
  std::uint32_t cell, triangle;
  std::vector<PointKey> points;
  std::vector<std::int32_t> support;
};

// Clips triangle t, searching from the cells in `start`; appends one piece per cell it
// meets with positive area, in the order the search finds them.
class TriangleClipper {
 public:
  TriangleClipper(const VoronoiComplex& complex, const WorkMesh& mesh);
  ~TriangleClipper();
  void clip(std::uint32_t t, std::vector<std::uint32_t> start, std::vector<ClipPiece>& out);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace shardkit::fracture::detail
