// White-box: the Bullet world behind contacts (libsim/src/contacts). Gravity comes from
// outside, as the Gravity action gives it: each step adds g dt to the velocities.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "contacts/contact_world.h"
#include "rigid_body.h"

namespace shardkit::sim::detail {
namespace {

constexpr double kDt = 1.0 / 240;
constexpr double kG = 9.81;

// A unit-density box of half-size h: its hull's eight corners and its inertia.
RigidShape box_shape(double h) {
  RigidShape s;
  for (int i = 0; i < 8; ++i) s.hull.push_back({i & 1 ? h : -h, i & 2 ? h : -h, i & 4 ? h : -h});
  s.mass = 8 * h * h * h;
  const double moment = s.mass * (2 * h) * (2 * h) / 6;
  s.inertia = {moment, 0, 0, 0, moment, 0, 0, 0, moment};
  s.radius = h * std::sqrt(3.0);
  return s;
}

void step_with_gravity(ContactWorld& world, int steps) {
  for (int k = 0; k < steps; ++k) {
    for (std::size_t i = 0; i < world.piece_count(); ++i) {
      const RigidState s = world.state(i);
      world.set_velocities(i, s.velocity + Vec3{0, -kG * kDt, 0}, s.angular_velocity);
    }
    world.step(kDt);
  }
}

TEST(ContactWorld, ABoxDroppedOnTheGroundComesToRestOnIt) {
  ContactWorld world;
  world.add_plane({0, 0, 0}, {0, 1, 0});
  RigidState start;
  start.position = {0, 1, 0};
  world.add_piece(box_shape(0.1), start);
  step_with_gravity(world, 3 * 240);
  const RigidState end = world.state(0);
  EXPECT_NEAR(end.position.y, 0.1, 0.002) << "resting on a face: the shrunk hull plus its margin is the box";
  EXPECT_LT(std::hypot(end.velocity.x, end.velocity.y, end.velocity.z), 0.05);
}

TEST(ContactWorld, AColumnOfTenBoxesStandsForTenSeconds) {
  ContactWorld world;
  world.add_plane({0, 0, 0}, {0, 1, 0});
  for (int i = 0; i < 10; ++i) {
    RigidState s;
    s.position = {0, 0.1 + 0.2 * i, 0};
    world.add_piece(box_shape(0.1), s);
  }
  step_with_gravity(world, 10 * 240);
  for (std::size_t i = 0; i < 10; ++i) {
    const RigidState s = world.state(i);
    // Standing: heights within 1% of a box's size (the bound for pieces at
    // rest); the top boxes creep sideways by up to about 6 mm in the 10 s (3%).
    EXPECT_NEAR(s.position.x, 0, 0.01) << "box " << i;
    EXPECT_NEAR(s.position.z, 0, 0.01) << "box " << i;
    EXPECT_NEAR(s.position.y, 0.1 + 0.2 * static_cast<double>(i), 0.002) << "box " << i;
  }
}

TEST(ContactWorld, PiecesDoNotPassThroughEachOther) {
  ContactWorld world;
  world.add_plane({0, 0, 0}, {0, 1, 0});
  RigidState low, high;
  low.position = {0, 0.1, 0};
  high.position = {0.05, 0.6, 0};
  world.add_piece(box_shape(0.1), low);
  world.add_piece(box_shape(0.1), high);
  step_with_gravity(world, 4 * 240);
  const RigidState a = world.state(0), b = world.state(1);
  EXPECT_GT(b.position.y - a.position.y, 0.19) << "the upper box rests on the lower one (or beside it)";
}

TEST(ContactWorld, TheSameCallsGiveTheSameBits) {
  auto run = [] {
    ContactWorld world;
    world.add_plane({0, 0, 0}, {0, 1, 0});
    for (int i = 0; i < 20; ++i) {
      RigidState s;
      s.position = {0.03 * (i % 3), 0.3 + 0.25 * i, 0.02 * (i % 5)};
      s.angular_velocity = {0.1 * i, 0, 0.05};
      world.add_piece(box_shape(0.1), s);
    }
    step_with_gravity(world, 480);
    std::vector<RigidState> out;
    for (std::size_t i = 0; i < world.piece_count(); ++i) out.push_back(world.state(i));
    return out;
  };
  const auto a = run(), b = run();
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].position, b[i].position);
    EXPECT_EQ(a[i].orientation, b[i].orientation);
  }
}

}  // namespace
}  // namespace shardkit::sim::detail
