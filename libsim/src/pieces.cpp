#include "pieces.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "convex_hull.h"

namespace shardkit::sim::detail {

RigidShape rigid_shape(const Part& part) {
  RigidShape s;
  const Mesh& m = part.mesh;
  s.hull = convex_hull_vertices(m.positions);
  for (const Vec3& p : s.hull) s.radius = std::max(s.radius, length(p));
  if (part.mass > 0) {
    s.mass = part.mass;
    s.inertia = part.inertia;
    s.volume = part.volume > 0 ? part.volume : 0;
  } else {
    const double r = std::max(s.radius, 1e-9);
    s.mass = 4.0 / 3.0 * std::numbers::pi * r * r * r;
    s.volume = s.mass;
    const double i = 0.4 * s.mass * r * r;
    s.inertia = {i, 0, 0, 0, i, 0, 0, 0, i};
  }
  double total = 0;
  for (const auto& t : m.triangles) {
    std::array<Vec3, 3> tri{m.positions[t[0]], m.positions[t[1]], m.positions[t[2]]};
    total += 0.5 * length(cross(tri[1] - tri[0], tri[2] - tri[0]));
    s.surface.push_back(tri);
    s.cumulative_area.push_back(total);
  }
  return s;
}

Vec3 surface_point(const RigidShape& shape, double pick, double u, double v) {
  if (shape.surface.empty()) return {};
  const double target = pick * shape.cumulative_area.back();
  std::size_t i = static_cast<std::size_t>(
      std::upper_bound(shape.cumulative_area.begin(), shape.cumulative_area.end(), target) - shape.cumulative_area.begin());
  i = std::min(i, shape.surface.size() - 1);
  if (u + v > 1) u = 1 - u, v = 1 - v;  // fold the square onto the triangle
  const auto& t = shape.surface[i];
  return t[0] + (t[1] - t[0]) * u + (t[2] - t[0]) * v;
}

}  // namespace shardkit::sim::detail
