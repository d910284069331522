// Cap loops in a plane's 2D coordinates: the shared step before every cap
// triangulation. Points are projected by dropping the plane normal's dominant axis,
// so the 2D coordinates are exact copies of two 3D ones.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "shardkit/fracture/fracture.h"
#include "work_mesh.h"

namespace shardkit::fracture::detail {

// The axis (0, 1, 2) of the plane normal's largest component; ties go to the lower.
inline int dominant_axis(const Plane& plane) {
  const double n[3] = {plane.a, plane.b, plane.c};
  int axis = 0;
  for (int k = 1; k < 3; ++k)
    if (std::fabs(n[k]) > std::fabs(n[axis])) axis = k;
  return axis;
}

inline Vec2 project_to_plane_axes(const Vec3& p, int axis) { return {p[(axis + 1) % 3], p[(axis + 2) % 3]}; }

struct ProjectedLoops {
  std::vector<std::uint32_t> vertices;                // mesh vertex of each 2D point
  std::vector<Vec2> points;
  std::vector<std::array<std::uint32_t, 2>> segments;  // into points, directed as the cap runs
};

// edges: directed mesh edges; with reverse the cap runs each one backwards.
inline ProjectedLoops project_loops(const std::vector<Vec3>& positions, const std::vector<std::array<std::uint32_t, 2>>& edges,
                                    int axis, bool reverse) {
  ProjectedLoops out;
  for (const auto& e : edges) out.vertices.insert(out.vertices.end(), e.begin(), e.end());
  std::sort(out.vertices.begin(), out.vertices.end());
  out.vertices.erase(std::unique(out.vertices.begin(), out.vertices.end()), out.vertices.end());
  auto local = [&](std::uint32_t v) {
    return static_cast<std::uint32_t>(std::lower_bound(out.vertices.begin(), out.vertices.end(), v) - out.vertices.begin());
  };
  out.points.reserve(out.vertices.size());
  for (std::uint32_t v : out.vertices) out.points.push_back(project_to_plane_axes(positions[v], axis));
  out.segments.reserve(edges.size());
  for (const auto& e : edges)
    out.segments.push_back(reverse ? std::array{local(e[1]), local(e[0])} : std::array{local(e[0]), local(e[1])});
  return out;
}

}  // namespace shardkit::fracture::detail
