// Turns the data model's Mesh into a WorkMesh: positions that are bit-for-bit equal
// (with -0 equal to +0) become one vertex, unreferenced vertices are dropped, and
// triangles that then repeat a vertex are dropped. No tolerance: near-equal points
// stay apart, because merging them would change the geometry at small scales.
#pragma once

#include "shardkit/parallel.h"
#include "work_mesh.h"

namespace shardkit::fracture::detail {

struct WeldStats {
  std::size_t merged_vertices = 0;
  std::size_t unreferenced_vertices = 0;
  std::size_t degenerate_triangles = 0;
};

// The result is the same for any thread count.
WorkMesh weld_exact(const Mesh& mesh, WeldStats& stats, const Parallel& parallel = Parallel(1));

}  // namespace shardkit::fracture::detail
