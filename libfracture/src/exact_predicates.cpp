#include "exact_predicates.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <cmath>

namespace shardkit::fracture::detail {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;

K::Plane_3 to_cgal(const Plane& p) { return K::Plane_3(p.a, p.b, p.c, p.d); }

// A static filter in front of CGAL's predicate (the technique of J. R. Shewchuk,
// "Adaptive Precision Floating-Point Arithmetic and Fast Robust Geometric Predicates",
// 1997): s = a*x + b*y + c*z + d in doubles is within 5u * M of the real value, with
// u = 2^-53 and M the sum of the terms' magnitudes (four roundings after exact
// inputs; -ffp-contract=off keeps them four). Beyond 8u * M the sign is certain and
// is the one CGAL would give; otherwise (and for magnitudes where products may
// underflow) CGAL decides. Inputs stay below 1e18 (validate), so nothing overflows.
// Most points of a cut are far from the plane: CGAL's interval filter switches the
// rounding mode for each of them, which made this pass 20 ns a point.
int filtered_side(const Plane& plane, const Vec3& p) {
  const double ax = plane.a * p.x, by = plane.b * p.y, cz = plane.c * p.z;
  const double s = ((ax + by) + cz) + plane.d;
  const double magnitude = ((std::fabs(ax) + std::fabs(by)) + std::fabs(cz)) + std::fabs(plane.d);
  if (!(magnitude > 0x1p-900)) return 2;
  const double bound = magnitude * 0x1p-50;
  if (s > bound) return 1;
  if (s < -bound) return -1;
  return 2;  // undecided
}

}  // namespace

void classify_points(const Plane& plane, const std::vector<Vec3>& points, std::vector<std::int8_t>& signs,
                     const Parallel& parallel) {
  const K::Plane_3 cgal_plane = to_cgal(plane);
  signs.resize(points.size());
  constexpr std::size_t kPointsPerBlock = 32768;
  parallel.for_blocks(points.size(), kPointsPerBlock, [&](std::size_t begin, std::size_t end) {
    const auto side = K().oriented_side_3_object();
    for (std::size_t i = begin; i < end; ++i) {
      const Vec3& p = points[i];
      const int quick = filtered_side(plane, p);
      signs[i] = static_cast<std::int8_t>(quick != 2 ? quick : side(cgal_plane, K::Point_3(p.x, p.y, p.z)));
    }
  });
}

bool same_plane(const Plane& p, const Plane& q) {
  const K::Plane_3 a = to_cgal(p), b = to_cgal(q);
  return a == b || a == b.opposite();
}

}  // namespace shardkit::fracture::detail
