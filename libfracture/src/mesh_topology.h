// Edge-based topology of an indexed triangle list: boundary and non-manifold counts,
// and connected components through manifold edges.
#pragma once

#include <cstdint>
#include <vector>

#include "shardkit/parallel.h"
#include "work_mesh.h"

namespace shardkit::fracture::detail {

struct EdgeCounts {
  std::size_t boundary = 0;      // used by exactly one triangle
  std::size_t non_manifold = 0;  // used by more than two, or by two in the same direction
  bool closed() const { return boundary == 0 && non_manifold == 0; }
};

EdgeCounts count_edges(const std::vector<Triangle>& triangles, std::size_t vertex_count);

// Components and their edge counts in one pass over the edges.
struct Topology {
  std::vector<std::uint32_t> labels;        // per triangle, as label_components gives them
  std::uint32_t count = 0;
  std::vector<EdgeCounts> component_edges;  // per component
  EdgeCounts total;
};
// `parallel` splits the edge bucketing and sorting (the result is the same for any
// thread count); the default is the calling thread.
Topology analyze_topology(const std::vector<Triangle>& triangles, std::size_t vertex_count,
                          const Parallel& parallel = Parallel(1));

// Labels each triangle with its component: triangles are connected when they share
// an edge used by exactly those two, in opposite directions. Solids that touch along
// an edge or at a vertex therefore stay apart. Labels are numbered in order of the
// lowest triangle index of each component. Returns the component count.
std::uint32_t label_components(const std::vector<Triangle>& triangles, std::size_t vertex_count,
                               std::vector<std::uint32_t>& labels);

// Same, over the subset `faces` of the triangles; labels are indexed like `faces`.
std::uint32_t label_components(const std::vector<Triangle>& triangles, const std::vector<std::uint32_t>& faces,
                               std::size_t vertex_count, std::vector<std::uint32_t>& labels);

}  // namespace shardkit::fracture::detail
