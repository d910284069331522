// Rigid pieces against planes: a dropped box lands on a face, bounces lower each
// time, never sinks into the floor, and comes to rest; a tilted one tips and spins.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "convex_hull.h"
#include "rigid_body.h"

namespace shardkit::sim::detail {
namespace {

// A box of half-extents (a, b, c) and mass m.
RigidShape box(double a, double b, double c, double m) {
  RigidShape s;
  s.mass = m;
  s.inertia = {m * (b * b + c * c) / 3, 0, 0, 0, m * (a * a + c * c) / 3, 0, 0, 0, m * (a * a + b * b) / 3};
  std::vector<Vec3> corners;
  for (int i = 0; i < 8; ++i) corners.push_back({i & 1 ? a : -a, i & 2 ? b : -b, i & 4 ? c : -c});
  corners.push_back({0, 0, 0});  // an interior point the hull must drop
  s.hull = convex_hull_vertices(corners);
  s.radius = std::sqrt(a * a + b * b + c * c);
  return s;
}

// Gravity, then Bounce, then Move, as a script would order them.
void step(const RigidShape& shape, RigidState& s, double dt, double g = 9.81) {
  s.velocity.y -= g * dt;
  bounce_on_plane(shape, s, {0, 0, 0}, {0, 1, 0}, 0.4, 0.5, 0.01, 2 * g * dt, dt);
  s.position = s.position + s.velocity * dt;
  s.orientation = integrate(s.orientation, s.angular_velocity, dt);
}

TEST(ConvexHull, KeepsOnlyTheCorners) {
  EXPECT_EQ(box(1, 2, 3, 1).hull.size(), 8u);
}

TEST(RigidBody, IntegrateRotatesByAngleTimesTime) {
  Quat q = integrate(Quat{}, {0, 0, std::numbers::pi}, 0.5);  // a quarter turn about z
  Vec3 x = rotate_by_matrix(q, {1, 0, 0});
  EXPECT_NEAR(x.x, 0, 1e-15);
  EXPECT_NEAR(x.y, 1, 1e-15);
}

TEST(RigidBody, DroppedBoxBouncesLowerAndComesToRestAboveTheFloor) {
  RigidShape shape = box(0.5, 0.25, 0.5, 2);
  RigidState s{{0, 2, 0}, {}, {}, {}};
  const double dt = 1.0 / 240;
  double lowest = 1e9, last_apex = 2, apex = 0;
  int apexes = 0;
  bool rising = false;
  for (int i = 0; i < 240 * 4; ++i) {
    step(shape, s, dt);
    lowest = std::min(lowest, lowest_hull_distance(shape, s, {0, 0, 0}, {0, 1, 0}));
    if (s.velocity.y > 0) rising = true, apex = std::max(apex, s.position.y);
    if (rising && s.velocity.y <= 0) {
      rising = false;
      if (apex < 0.25 + 1e-3) continue;  // resting contact, not a bounce
      EXPECT_LT(apex, last_apex);
      last_apex = apex, apex = 0, ++apexes;
    }
  }
  EXPECT_GE(apexes, 2);
  EXPECT_GE(lowest, -1e-12);  // never below the floor at the end of a step
  EXPECT_NEAR(s.position.y, 0.25, 1e-3);  // resting on its large face
  EXPECT_LT(length(s.velocity), 0.05);
  EXPECT_LT(length(s.angular_velocity), 0.05);
}

TEST(RigidBody, TiltedBoxTipsOverAndSpins) {
  RigidShape shape = box(0.5, 0.5, 0.1, 1);
  RigidState s{{0, 1, 0}, integrate(Quat{}, {0.0, 0.0, 1.0}, 0.6), {2, 0, 0}, {}};
  const double dt = 1.0 / 240;
  double max_spin = 0;
  for (int i = 0; i < 240 * 3; ++i) {
    step(shape, s, dt);
    max_spin = std::max(max_spin, length(s.angular_velocity));
  }
  EXPECT_GT(max_spin, 1.0);  // the corner hit set it spinning
  EXPECT_GE(lowest_hull_distance(shape, s, {0, 0, 0}, {0, 1, 0}), -1e-12);
  EXPECT_LT(s.position.y, 0.6);  // it lies down on a face
}

}  // namespace
}  // namespace shardkit::sim::detail
