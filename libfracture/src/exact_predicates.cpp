#include "exact_predicates.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

namespace shardkit::fracture::detail {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;

K::Plane_3 to_cgal(const Plane& p) { return K::Plane_3(p.a, p.b, p.c, p.d); }

}  // namespace

void classify_points(const Plane& plane, const std::vector<Vec3>& points, std::vector<std::int8_t>& signs) {
  const K::Plane_3 cgal_plane = to_cgal(plane);
  const auto side = K().oriented_side_3_object();
  signs.resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec3& p = points[i];
    signs[i] = static_cast<std::int8_t>(side(cgal_plane, K::Point_3(p.x, p.y, p.z)));
  }
}

bool same_plane(const Plane& p, const Plane& q) {
  const K::Plane_3 a = to_cgal(p), b = to_cgal(q);
  return a == b || a == b.opposite();
}

}  // namespace shardkit::fracture::detail
