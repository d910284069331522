// The only CGAL translation unit of libsim.
#include "convex_hull.h"

#include <algorithm>
#include <iterator>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/convex_hull_3.h>

namespace shardkit::sim::detail {

std::vector<Vec3> convex_hull_vertices(const std::vector<Vec3>& points) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  std::vector<K::Point_3> in;
  in.reserve(points.size());
  for (const Vec3& p : points) in.emplace_back(p.x, p.y, p.z);
  std::vector<K::Point_3> extreme;
  CGAL::extreme_points_3(in, std::back_inserter(extreme));
  // CGAL's output order is its own; sort for a deterministic hull.
  std::vector<Vec3> out;
  out.reserve(extreme.size());
  for (const K::Point_3& p : extreme) out.push_back({p.x(), p.y(), p.z()});
  std::sort(out.begin(), out.end(), [](const Vec3& a, const Vec3& b) {
    if (a.x != b.x) return a.x < b.x;
    if (a.y != b.y) return a.y < b.y;
    return a.z < b.z;
  });
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace shardkit::sim::detail
