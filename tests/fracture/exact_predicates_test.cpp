// White-box: the plane-side test that every cut starts with. Its static filter
// (exact_predicates.cpp) must give CGAL's exact answer for every point it decides,
// at any scale, and blocks in parallel must give the one-thread answer.
#include <cmath>
#include <cstdint>
#include <vector>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <gtest/gtest.h>

#include "exact_predicates.h"
#include "shardkit/mix64.h"

namespace shardkit::fracture::detail {
namespace {

using Exact = CGAL::Exact_predicates_exact_constructions_kernel;

int exact_side(const Plane& pl, const Vec3& p) {
  const Exact::FT s = Exact::FT(pl.a) * p.x + Exact::FT(pl.b) * p.y + Exact::FT(pl.c) * p.z + Exact::FT(pl.d);
  return CGAL::sign(s);
}

// A uniform double in [-1, 1) from a counter.
double unit(std::uint64_t& state) { return static_cast<double>(mix64(++state) >> 11) * 0x1p-52 - 1.0; }

// Points on, within a few ulps of, and far from planes in general position, at the
// scales the tools accept (1e-300 to 1e17).
std::vector<std::pair<Plane, Vec3>> cases() {
  std::vector<std::pair<Plane, Vec3>> out;
  std::uint64_t state = 7;
  for (double scale : {1e-300, 1e-30, 1.0, 1e6, 1e17}) {
    for (int i = 0; i < 2000; ++i) {
      const Vec3 n{unit(state), unit(state), unit(state)};
      const Vec3 q{unit(state) * scale, unit(state) * scale, unit(state) * scale};
      const Plane pl{n.x, n.y, n.z, -(n.x * q.x + n.y * q.y + n.z * q.z)};
      // q itself is within rounding of the plane; nudged by a few ulps either way and
      // then moved off it by a growing multiple of the scale.
      for (double off : {0.0, 1e-16, -1e-16, 1e-12, -3e-9, 0.5}) {
        const double t = off * scale;
        out.push_back({pl, Vec3{q.x + t * n.x, std::nextafter(q.y, q.y + 1), q.z - t * n.z}});
        out.push_back({pl, Vec3{q.x + t, q.y, q.z}});
      }
    }
  }
  // Exactly on: a plane through the origin and integer points on it.
  out.push_back({{1, 2, 3, 0}, {3, 0, -1}});
  out.push_back({{1, 2, 3, -6}, {1, 1, 1}});
  return out;
}

TEST(ExactPredicates, PlaneSideIsCgalsExactSignAtEveryScale) {
  int decided_zero = 0;
  for (const auto& [plane, point] : cases()) {
    std::vector<std::int8_t> sign;
    classify_points(plane, {point}, sign);
    ASSERT_EQ(sign[0], exact_side(plane, point))
        << "plane " << plane.a << " " << plane.b << " " << plane.c << " " << plane.d << " point " << point.x << " "
        << point.y << " " << point.z;
    decided_zero += sign[0] == 0;
  }
  EXPECT_GE(decided_zero, 2) << "the exactly-on cases are found on the plane";
}

TEST(ExactPredicates, PlaneSideBlocksAgreeWithOneThread) {
  std::vector<Vec3> points;
  std::uint64_t state = 11;
  for (int i = 0; i < 100000; ++i) points.push_back({unit(state), unit(state), unit(state)});
  const Plane plane{0.3, -0.2, 1, 0.01};
  std::vector<std::int8_t> one, many;
  classify_points(plane, points, one, Parallel(1));
  classify_points(plane, points, many, Parallel(3));
  EXPECT_EQ(one, many);
}

}  // namespace
}  // namespace shardkit::fracture::detail
