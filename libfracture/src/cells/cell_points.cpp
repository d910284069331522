#include "cell_points.h"

#include <algorithm>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>

namespace shardkit::fracture::detail {
namespace {

using EK = CGAL::Exact_predicates_exact_constructions_kernel;
EK::Point_3 ek(const Vec3& p) { return {p.x, p.y, p.z}; }

double rounded(const EK::FT& x) { return CGAL::to_double(CGAL::exact(x)); }

// The mesh triangle's plane meets the Voronoi edge of seeds s, t, u in one point.
// Degenerate cases (a triangle containing the edge) fall back to its centroid.
Vec3 exact_triangle_point(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& s, const Vec3& t, const Vec3& u) {
  const EK::Plane_3 tri(ek(a), ek(b), ek(c));
  const EK::Plane_3 st = CGAL::bisector(ek(s), ek(t)), su = CGAL::bisector(ek(s), ek(u));
  auto hit = CGAL::intersection(tri, st, su);
  if (hit)
    if (const EK::Point_3* p = boost::get<EK::Point_3>(&*hit)) return {rounded(p->x()), rounded(p->y()), rounded(p->z())};
  return (a + b + c) * (1.0 / 3.0);
}

const Vec3* lookup(const std::vector<std::pair<PointKey, Vec3>>& table, const PointKey& key) {
  auto it = std::lower_bound(table.begin(), table.end(), key, [](const auto& e, const PointKey& k) { return e.first < k; });
  return it != table.end() && it->first == key ? &it->second : nullptr;
}

}  // namespace

PointPositions::PointPositions(const VoronoiComplex& complex, const WorkMesh& mesh, std::vector<PointKey> keys,
                               const Parallel& parallel)
    : vc_(complex), mesh_(mesh) {
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  triangle_points_.resize(keys.size());
  parallel.for_blocks(keys.size(), 64, [&](std::size_t begin, std::size_t end) {
    for (std::size_t q = begin; q < end; ++q) {
      const PointKey& k = keys[q];
      const Triangle& tri = mesh_.triangles[k.v[1]];
      triangle_points_[q] = {k, exact_triangle_point(mesh_.positions[tri[0]], mesh_.positions[tri[1]], mesh_.positions[tri[2]],
                                                     vc_.seeds[k.v[2]], vc_.seeds[k.v[3]], vc_.seeds[k.v[4]])};
    }
  });
}

// On the mesh edge a-b where f(x) = (x - m).(s_t - s_s) is zero, m the seeds'
// midpoint, interpolated from the nearer end so the rounding error stays small.
Vec3 PointPositions::edge_point(const PointKey& key) const {
  const Vec3 a = mesh_.positions[key.v[1]], b = mesh_.positions[key.v[2]];
  const Vec3 s = vc_.seeds[key.v[3]], t = vc_.seeds[key.v[4]];
  const Vec3 m = (s + t) * 0.5, n = t - s;
  const double fa = dot(a - m, n), fb = dot(b - m, n);
  double u = fa - fb != 0 ? fa / (fa - fb) : 0.5;
  u = std::clamp(u, 0.0, 1.0);
  return u <= 0.5 ? lerp(a, b, u) : lerp(b, a, 1 - u);
}

Vec3 PointPositions::position(const PointKey& key) const {
  switch (key.kind()) {
    case PointKind::original: return mesh_.positions[key.v[1]];
    case PointKind::edge_point: return edge_point(key);
    case PointKind::voronoi_vertex: return vc_.vertex_positions[key.v[1]];
    case PointKind::triangle_point:
      if (const Vec3* p = lookup(triangle_points_, key)) return *p;
      break;
    case PointKind::cap_extra:
      if (const Vec3* p = lookup(extras_, key)) return *p;
      break;
  }
  return {};
}

void PointPositions::add_cap_extra(const PointKey& key, const Vec3& p) {
  auto it = std::lower_bound(extras_.begin(), extras_.end(), key, [](const auto& e, const PointKey& k) { return e.first < k; });
  extras_.insert(it, {key, p});
}

}  // namespace shardkit::fracture::detail
