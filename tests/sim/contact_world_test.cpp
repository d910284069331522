// White-box: the Bullet world behind contacts (libsim/src/contacts). Gravity comes from
// outside, as the Gravity action gives it: each step adds g dt to the velocities.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "contacts/contact_world.h"
#include "contacts/convex_parts.h"
#include "convex_hull.h"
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
  s.volume = s.mass;
  return s;
}

RigidState at(Vec3 position, Vec3 velocity = {}) {
  RigidState s;
  s.position = position;
  s.velocity = velocity;
  return s;
}

double speed(const RigidState& s) { return length(s.velocity); }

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

TEST(ContactWorld, PiecesAtRestFallAsleepAndAnImpulseWakesThem) {
  ContactWorld world;
  world.add_plane({0, 0, 0}, {0, 1, 0});
  world.add_piece(box_shape(0.1), at({0, 0.3, 0}));
  step_with_gravity(world, 4 * 240);
  ASSERT_TRUE(world.asleep(0)) << "Gravity's steady pull does not keep a resting piece awake";
  const RigidState resting = world.state(0);
  step_with_gravity(world, 240);
  EXPECT_TRUE(world.asleep(0));
  EXPECT_EQ(world.state(0).position, resting.position) << "asleep: not moved at all";
  // A kick (an Explosion's, say) is not steady: it wakes the piece.
  world.set_velocities(0, {0, 3, 0}, {});
  world.step(kDt);
  EXPECT_FALSE(world.asleep(0));
  EXPECT_GT(world.state(0).position.y, resting.position.y);
}

// Bullet sleeps a body only with its whole island, the bodies its broadphase boxes
// link. Box 0 rests on the ground; box 1 hovers diagonally beside it, turned 45
// degrees, near enough that their boxes overlap (one island) but 4 cm from touching,
// and bobs up and down forever. Box 2 is held 3 m up until `drop` steps, then falls.
void step_beside_a_bobbing_box(ContactWorld& world, int steps, int& clock, int drop) {
  for (int k = 0; k < steps; ++k, ++clock) {
    for (std::size_t i : {0, 2}) {
      const RigidState s = world.state(i);
      world.set_velocities(i, i == 2 && clock < drop ? Vec3{} : s.velocity + Vec3{0, -kG * kDt, 0},
                           s.angular_velocity);
    }
    world.set_velocities(1, {0, (clock / 12) % 2 ? -1.0 : 1.0, 0}, {});
    world.step(kDt);
  }
}

TEST(ContactWorld, APieceAtRestSleepsWhileItsIslandStillMoves) {
  ContactWorld world;
  world.add_plane({0, 0, 0}, {0, 1, 0});
  world.add_piece(box_shape(0.1), at({0, 0.1, 0}));
  RigidState bobbing = at({0.2, 0.25, 0.2});
  bobbing.orientation = {0, std::sin(M_PI / 8), 0, std::cos(M_PI / 8)};
  world.add_piece(box_shape(0.1), bobbing);
  world.add_piece(box_shape(0.1), at({0, 3, 0}));
  const int drop = 2 * 240;
  int clock = 0;
  step_beside_a_bobbing_box(world, 240, clock, drop);
  EXPECT_TRUE(world.asleep(0)) << "still for a second and touching nothing that moves";
  EXPECT_FALSE(world.asleep(1));
  const RigidState resting = world.state(0);
  step_beside_a_bobbing_box(world, 240, clock, drop);
  EXPECT_TRUE(world.asleep(0));
  EXPECT_EQ(world.state(0).position, resting.position);
  EXPECT_NEAR(resting.position.y, 0.1, 0.002);
  // Box 2 lands on it at 7 m/s: that wakes it, and the two come to rest in a column.
  bool woke = false;
  for (int k = 0; k < 3 * 240; ++k) {
    step_beside_a_bobbing_box(world, 1, clock, drop);
    woke = woke || !world.asleep(0);
  }
  EXPECT_TRUE(woke) << "a moving box landing on a resting one wakes it";
  EXPECT_NEAR(world.state(0).position.y, 0.1, 0.002);
  EXPECT_NEAR(world.state(2).position.y, 0.3, 0.004) << "the dropped box stands on it";
  EXPECT_TRUE(world.asleep(0) && world.asleep(2)) << "and both rest again";
}

TEST(ContactWorld, WhatRestsOnARemovedPieceFalls) {
  ContactWorld world;
  world.add_plane({0, 0, 0}, {0, 1, 0});
  world.add_piece(box_shape(0.1), at({0, 0.1, 0}));
  world.add_piece(box_shape(0.1), at({0, 0.3, 0}));
  step_with_gravity(world, 3 * 240);
  ASSERT_TRUE(world.asleep(0) && world.asleep(1));
  world.remove_piece(0);  // what KillOld or Sink does
  step_with_gravity(world, 240);
  EXPECT_NEAR(world.state(1).position.y, 0.1, 0.002) << "the upper box fell to the ground";
}

TEST(ContactWorld, AStackComesToRestWithoutJitterAndWithinOnePercentOverlap) {
  ContactWorld world;
  world.add_plane({0, 0, 0}, {0, 1, 0});
  for (int i = 0; i < 10; ++i) world.add_piece(box_shape(0.1), at({0.01 * (i % 2), 0.1 + 0.21 * i, 0}));
  double deepest = 0;
  for (int k = 0; k < 6 * 240; ++k) {
    step_with_gravity(world, 1);
    if (k > 2 * 240) deepest = std::max(deepest, world.deepest_penetration());
  }
  EXPECT_LT(deepest, 0.01) << "deepest overlap between two boxes at rest, as a fraction of a box's size";
  for (std::size_t i = 0; i < 10; ++i) EXPECT_TRUE(world.asleep(i)) << "box " << i << " still jitters";
}

TEST(ContactWorld, AFastSmallPieceDoesNotPassThroughAThinWall) {
  // 50 m/s is 21 cm a step at 240 Hz; the wall is 1 cm thick, the piece 4 cm wide.
  ContactWorld world;
  world.add_box({1, -1, -1}, {1.01, 1, 1});
  world.add_piece(box_shape(0.02), at({0, 0, 0}, {50, 0, 0}));
  for (int k = 0; k < 48; ++k) world.step(kDt);
  EXPECT_LT(world.state(0).position.x, 1.0) << "the piece tunnelled through the wall";
}

TEST(ContactWorld, EverySurfaceDomainIsAColliderToLandOn) {
  struct Case {
    const char* name;
    void (*add)(ContactWorld&);
    double top;  // the collider's height under the drop point
  };
  const Case cases[] = {
      {"sphere", [](ContactWorld& w) { w.add_sphere({0, 0, 0}, 0.5); }, 0.5},
      {"cylinder", [](ContactWorld& w) { w.add_cylinder({0, -1, 0}, {0, 1.5, 0}, 0.5); }, 0.5},
      {"cone", [](ContactWorld& w) { w.add_cone({0, 0.5, 0}, {0, -1.5, 0}, 0.8); }, 0.5},
      {"triangles",
       [](ContactWorld& w) {
         w.add_triangles({{-1, 0.5, -1}, {1, 0.5, -1}, {1, 0.5, 1}, {-1, 0.5, 1}}, {{{0, 2, 1}}, {{0, 3, 2}}});
       },
       0.5},
  };
  for (const Case& c : cases) {
    ContactWorld world;
    c.add(world);
    world.add_piece(box_shape(0.05), at({0, 1.2, 0}));
    step_with_gravity(world, 240);
    const RigidState s = world.state(0);
    // On a round top the box may tip and slide off; it never goes through.
    if (std::abs(s.position.x) < 0.2 && std::abs(s.position.z) < 0.2) {
      EXPECT_GT(s.position.y, c.top + 0.03) << c.name;
    }
    EXPECT_GT(s.position.y, c.top - 0.6) << c.name << ": fell through";
  }
}

// A closed U (an extruded U-shaped polygon, centre of mass at the origin), s units a
// grid step: arms 2 wide and 3 tall either side of a gap 2 wide over a bar 1 tall.
Mesh u_mesh(double s, double depth) {
  const double cy = 33.0 / 18;  // the polygon's centroid height
  const double outline[10][2] = {{-3, 0}, {3, 0}, {3, 1}, {3, 4}, {1, 4}, {1, 1}, {-1, 1}, {-1, 4}, {-3, 4}, {-3, 1}};
  Mesh m;
  for (int side = 0; side < 2; ++side)
    for (const auto& p : outline) m.positions.push_back({p[0] * s, (p[1] - cy) * s, side ? depth / 2 : -depth / 2});
  auto front = [](std::uint32_t i) { return i + 10; };
  const std::uint32_t cap[8][3] = {{0, 1, 2}, {0, 2, 5}, {0, 5, 6}, {0, 6, 9}, {5, 2, 3}, {5, 3, 4}, {9, 6, 7}, {9, 7, 8}};
  for (const auto& t : cap) {
    m.triangles.push_back({front(t[0]), front(t[1]), front(t[2])});
    m.triangles.push_back({t[0], t[2], t[1]});
  }
  for (std::uint32_t i = 0; i < 10; ++i) {
    const std::uint32_t j = (i + 1) % 10;
    m.triangles.push_back({i, j, front(j)});
    m.triangles.push_back({i, front(j), front(i)});
  }
  m.triangle_material.assign(m.triangles.size(), 0);
  return m;
}

TEST(ConvexParts, AUShapedPieceSplitsAndABoxIsNearEnoughConvex) {
  const Mesh u = u_mesh(0.05, 0.3);
  const std::vector<Vec3> hull = convex_hull_vertices(u.positions);
  const double volume = 18 * 0.05 * 0.05 * 0.3;
  EXPECT_NEAR(hull_volume(hull), 24 * 0.05 * 0.05 * 0.3, 1e-9);
  const ConvexParts parts = convex_parts(u, volume, hull);
  EXPECT_GE(parts.size(), 2u);
  double total = 0;
  for (const auto& p : parts) total += hull_volume(p);
  EXPECT_LT(total, 1.1 * volume) << "the parts cover the U, not its hull";
  EXPECT_GT(total, 0.95 * volume);
  const RigidShape box = box_shape(0.1);
  Mesh box_mesh = u;  // any closed mesh: a box's own hull is within the slack
  EXPECT_TRUE(convex_parts(box_mesh, hull_volume(box.hull), box.hull).empty());
}

TEST(ContactWorld, AUPieceHoldsABoxDroppedIntoIt) {
  const double s = 0.05, depth = 0.3;
  const Mesh u = u_mesh(s, depth);
  RigidShape shape;
  shape.hull = convex_hull_vertices(u.positions);
  shape.volume = 18 * s * s * depth;
  shape.mass = shape.volume * 1000;
  const double w = 6 * s, h = 4 * s;
  shape.inertia = {shape.mass * (h * h + depth * depth) / 12, 0, 0, 0, shape.mass * (w * w + depth * depth) / 12, 0,
                   0, 0, shape.mass * (w * w + h * h) / 12};
  for (const Vec3& p : shape.hull) shape.radius = std::max(shape.radius, length(p));
  const ConvexParts parts = convex_parts(u, shape.volume, shape.hull);
  ASSERT_GE(parts.size(), 2u);
  ContactWorld world;
  world.add_plane({0, 0, 0}, {0, 1, 0});
  world.add_piece(shape, at({0, 33.0 / 18 * s, 0}), parts);
  RigidShape small = box_shape(0.4 * s);
  small.mass *= 1000, small.inertia = {small.inertia[0] * 1000, 0, 0, 0, small.inertia[4] * 1000, 0, 0, 0, small.inertia[8] * 1000};
  world.add_piece(small, at({0, 6 * s, 0}));
  step_with_gravity(world, 2 * 240);
  const RigidState box = world.state(1);
  EXPECT_NEAR(box.position.y, 1.4 * s, 0.1 * s) << "in the gap, on the U's bar (its hull's top is at " << 4 * s << ")";
  EXPECT_NEAR(box.position.x, 0, s);
}

// Two unit-density boxes side by side along x, glued over their shared face.
std::unique_ptr<ContactWorld> glued_pair(double strength) {
  ContactSettings settings;
  settings.glue_strength = strength;
  auto world = std::make_unique<ContactWorld>(settings);
  world->add_piece(box_shape(0.1), at({-0.1, 1, 0}));
  world->add_piece(box_shape(0.1), at({0.1, 1, 0}));
  world->add_bond(0, 1, 0.2 * 0.2);
  return world;
}

// Pulls piece 1 along +x with force f for `steps` steps (no gravity).
void pull(ContactWorld& world, double f, int steps) {
  const double mass = box_shape(0.1).mass;
  for (int k = 0; k < steps; ++k) {
    for (std::size_t i = 0; i < 2; ++i) {
      const RigidState s = world.state(i);
      world.set_velocities(i, s.velocity + Vec3{i == 1 ? f / mass * kDt : 0, 0, 0}, s.angular_velocity);
    }
    world.step(kDt);
  }
}

TEST(ContactWorld, ABondBreaksOnlyAboveItsStrength) {
  // Pulling one of two equal boxes with force f, the bond carries f / 2 in tension.
  const double strength = 1000, area = 0.04, holds = 2 * 0.9 * strength * area, breaks = 2 * 1.1 * strength * area;
  const auto weak_world = glued_pair(strength);
  ContactWorld& weak = *weak_world;
  pull(weak, holds, 240);
  EXPECT_EQ(weak.cluster_size(0), 2u) << "90% of its strength: the bond holds";
  EXPECT_EQ(weak.bonds_left(), 1u);
  EXPECT_NEAR(weak.state(1).position.x - weak.state(0).position.x, 0.2, 1e-9) << "glued pieces move as one";
  const auto strong_world = glued_pair(strength);
  ContactWorld& strong = *strong_world;
  pull(strong, breaks, 240);
  EXPECT_EQ(strong.cluster_size(0), 1u) << "110% of its strength: the bond breaks";
  EXPECT_EQ(strong.bonds_left(), 0u);
  EXPECT_GT(strong.state(1).position.x - strong.state(0).position.x, 0.25) << "and the pulled piece goes";
}

TEST(ContactWorld, AnUnbrokenClusterFallsAsOne) {
  const auto owned = glued_pair(1e6);
  ContactWorld& world = *owned;
  world.add_plane({0, 0, 0}, {0, 1, 0});
  step_with_gravity(world, 5 * 240);
  EXPECT_EQ(world.cluster_size(1), 2u);
  EXPECT_TRUE(world.asleep(0) && world.asleep(1)) << "a glued cluster at rest sleeps like a piece";
  const RigidState a = world.state(0), b = world.state(1);
  EXPECT_NEAR(a.position.y, 0.1, 0.003);
  EXPECT_NEAR(b.position.y, 0.1, 0.003);
  EXPECT_NEAR(length(b.position - a.position), 0.2, 1e-9) << "glued: the two keep their distance";
}

TEST(ContactWorld, AGluedWallHitAtOneCornerCrumblesFromThatCorner) {
  // A wall of 6 x 4 boxes (0.2 units, unit density) in the x-y plane on the ground,
  // each glued to its neighbours; a box five times as heavy hits its top left corner
  // at 20 units/s.
  ContactSettings settings;
  settings.glue_strength = 300;
  ContactWorld world(settings);
  world.add_plane({0, 0, 0}, {0, 1, 0});
  const int columns = 6, rows = 4;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < columns; ++c) world.add_piece(box_shape(0.1), at({0.2 * c, 0.1 + 0.2 * r, 0}));
  auto id = [&](int c, int r) { return static_cast<std::size_t>(r * columns + c); };
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < columns; ++c) {
      if (c + 1 < columns) world.add_bond(id(c, r), id(c + 1, r), 0.04);
      if (r + 1 < rows) world.add_bond(id(c, r), id(c, r + 1), 0.04);
    }
  RigidShape heavy = box_shape(0.08);
  const double k = 5;
  heavy.mass *= k, heavy.inertia = {heavy.inertia[0] * k, 0, 0, 0, heavy.inertia[4] * k, 0, 0, 0, heavy.inertia[8] * k};
  world.add_piece(heavy, at({0, 0.1 + 0.2 * (rows - 1), -1}, {0, 0, 20}));
  step_with_gravity(world, 240);
  EXPECT_EQ(world.cluster_size(id(0, rows - 1)), 1u) << "the corner that was hit came off";
  int freed = 0;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < columns; ++c)
      if (world.cluster_size(id(c, r)) == 1) {
        ++freed;
        EXPECT_LT(c, columns / 2) << "piece (" << c << ", " << r << ") came off on the side away from the hit";
      }
  EXPECT_LT(freed, columns * rows / 2);
  EXPECT_GT(world.cluster_size(id(columns - 1, 0)), 1u) << "the far bottom corner is still glued";
  EXPECT_GT(world.bonds_left(), 0u);
}

// A glued statue: a column of 2 x 6 x 2 boxes (0.2 units, unit density), tilted by 30
// degrees about z so that one bottom corner lands first, dropped from `drop` units up.
struct Statue {
  std::unique_ptr<ContactWorld> world;
  std::vector<int> level;  // each piece's row, 0 at the bottom
  std::size_t corner = 0;  // the piece that lands first
  std::size_t bonds = 0;
};

Statue dropped_statue(double strength, double crush, double drop, double turn = M_PI / 6) {
  ContactSettings settings;
  settings.glue_strength = strength;
  settings.crush_strength = crush;
  Statue statue;
  statue.world = std::make_unique<ContactWorld>(settings);
  ContactWorld& world = *statue.world;
  world.add_plane({0, 0, 0}, {0, 1, 0});
  const double c = std::cos(turn), s = std::sin(turn);
  const double centre = 0.2 * s + 0.6 * c + drop;  // the lowest corner (-0.2, -0.6) at `drop`
  auto id = [](int x, int y, int z) { return static_cast<std::size_t>((y * 2 + x) * 2 + z); };
  for (int y = 0; y < 6; ++y)
    for (int x = 0; x < 2; ++x)
      for (int z = 0; z < 2; ++z) {
        const double px = -0.1 + 0.2 * x, py = -0.5 + 0.2 * y;
        RigidState state = at({px * c - py * s, centre + px * s + py * c, -0.1 + 0.2 * z});
        state.orientation = {0, 0, std::sin(turn / 2), std::cos(turn / 2)};
        world.add_piece(box_shape(0.1), state);
        statue.level.push_back(y);
      }
  for (int y = 0; y < 6; ++y)
    for (int x = 0; x < 2; ++x)
      for (int z = 0; z < 2; ++z) {
        if (x == 0) world.add_bond(id(x, y, z), id(1, y, z), 0.04), ++statue.bonds;
        if (z == 0) world.add_bond(id(x, y, z), id(x, y, 1), 0.04), ++statue.bonds;
        if (y < 5) world.add_bond(id(x, y, z), id(x, y + 1, z), 0.04), ++statue.bonds;
      }
  statue.corner = id(0, 0, 0);
  return statue;
}

TEST(ContactWorld, ADroppedGluedStatueCracksWhereItLands) {
  Statue statue = dropped_statue(100, -1, 0.8);
  ContactWorld& world = *statue.world;
  step_with_gravity(world, 240);
  const std::size_t top = world.piece_count() - 1;
  EXPECT_LT(world.bonds_left(), statue.bonds) << "the landing broke bonds";
  EXPECT_FALSE(world.same_cluster(statue.corner, top)) << "the corner it landed on broke off";
  int off = 0;
  for (std::size_t i = 0; i < world.piece_count(); ++i) {
    if (world.same_cluster(i, top)) continue;
    ++off;
    EXPECT_LE(statue.level[i], 2) << "piece " << i << " of row " << statue.level[i] << " broke off far from the ground";
  }
  EXPECT_GT(off, 0);
  EXPECT_GE(world.cluster_size(top), 12u) << "the upper half is still one piece";
}

TEST(ContactWorld, AStatueLandingOnItsBaseIsCrushedThereOnlyAboveItsCrushStrength) {
  // Flat on its base the landing only presses the bottom row into the one above it:
  // no tension or shear, so nothing breaks unless compression can.
  Statue crushed = dropped_statue(100, -1, 0.8, 0);  // crush 10 x 100
  step_with_gravity(*crushed.world, 240);
  ContactWorld& world = *crushed.world;
  const std::size_t top = world.piece_count() - 1;
  EXPECT_LT(world.bonds_left(), crushed.bonds) << "the bottom row was crushed";
  for (std::size_t i = 0; i < world.piece_count(); ++i)
    if (!world.same_cluster(i, top)) {
      EXPECT_EQ(crushed.level[i], 0) << "piece " << i << " broke off above the bottom row";
    }
  for (const auto& [crush, drop] : {std::pair{1e9, 0.8}, std::pair{-1.0, 0.01}}) {
    Statue whole = dropped_statue(100, crush, drop, 0);
    step_with_gravity(*whole.world, 240);
    EXPECT_EQ(whole.world->bonds_left(), whole.bonds) << "crush " << crush << ", dropped " << drop << ": stays whole";
  }
}

// A sliver glued under a cluster 15,000 times its mass takes the whole landing: the
// solver's impulse for the cluster, over the sliver's mass, would send it off at
// thousands of units a second once its bond breaks. A collision with a heavier body
// sends a light one off at most twice as fast (a ball off a bat), and so does ours.
TEST(ContactWorld, ASliverBrokenOffALandingClusterLeavesNoFasterThanTwiceTheLanding) {
  ContactSettings settings;
  settings.glue_strength = 100;
  ContactWorld world(settings);
  world.add_plane({0, 0, 0}, {0, 1, 0});
  const double landing = 5;
  world.add_piece(box_shape(0.5), at({0, 0.59, 0}, {0, -landing, 0}));
  world.add_piece(box_shape(0.02), at({0.3, 0.07, 0.3}, {0, -landing, 0}));
  world.add_bond(0, 1, 0.0016);
  double fastest = 0;
  for (int k = 0; k < 60; ++k) {
    step_with_gravity(world, 1);
    fastest = std::max(fastest, speed(world.state(1)));
  }
  EXPECT_FALSE(world.same_cluster(0, 1)) << "the landing broke the bond";
  EXPECT_LE(fastest, 2 * (landing + 0.25 * kG)) << "the sliver left at " << fastest;
}

TEST(ContactWorld, GlueAndConvexPartsGiveTheSameBitsEachRun) {
  auto run = [] {
    ContactSettings settings;
    settings.glue_strength = 500;
    ContactWorld world(settings);
    world.add_plane({0, 0, 0}, {0, 1, 0});
    for (int i = 0; i < 12; ++i) world.add_piece(box_shape(0.1), at({0.2 * (i % 4), 0.5 + 0.2 * (i / 4), 0}));
    for (int i = 0; i + 1 < 12; ++i) world.add_bond(i, i + 1, 0.04);
    const Mesh u = u_mesh(0.05, 0.3);
    RigidShape shape;
    shape.hull = convex_hull_vertices(u.positions);
    shape.volume = shape.mass = 18 * 0.05 * 0.05 * 0.3;
    shape.inertia = {1e-4, 0, 0, 0, 1e-4, 0, 0, 0, 1e-4};
    shape.radius = 0.2;
    world.add_piece(shape, at({0.3, 2, 0}, {0, -5, 0}), convex_parts(u, shape.volume, shape.hull));
    step_with_gravity(world, 480);
    std::vector<RigidState> out;
    for (std::size_t i = 0; i < world.piece_count(); ++i) out.push_back(world.state(i));
    return out;
  };
  const auto a = run(), b = run();
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].position, b[i].position);
    EXPECT_EQ(a[i].orientation, b[i].orientation);
  }
}

}  // namespace
}  // namespace shardkit::sim::detail

#include "crack_neighbours.h"

namespace shardkit::sim::detail {
namespace {

// An axis-aligned box part from lo to hi; faces whose outward normal is in `caps`
// (+x = 0, -x = 1, +y = 2, ...) get the interior material 1, the rest material 0.
Part box_between(Vec3 lo, Vec3 hi, std::vector<int> caps) {
  Part p;
  p.centre_of_mass = (lo + hi) * 0.5;
  const Vec3 h = (hi - lo) * 0.5;
  for (int i = 0; i < 8; ++i) p.mesh.positions.push_back({i & 1 ? h.x : -h.x, i & 2 ? h.y : -h.y, i & 4 ? h.z : -h.z});
  // Faces as (outward axis index, its two triangles), counter-clockwise from outside.
  const std::uint32_t faces[6][6] = {{1, 3, 7, 1, 7, 5}, {0, 4, 6, 0, 6, 2}, {2, 6, 7, 2, 7, 3},
                                     {0, 1, 5, 0, 5, 4}, {4, 5, 7, 4, 7, 6}, {0, 2, 3, 0, 3, 1}};
  for (int f = 0; f < 6; ++f) {
    const std::uint32_t material = std::find(caps.begin(), caps.end(), f) != caps.end() ? 1 : 0;
    for (int t = 0; t < 2; ++t) {
      p.mesh.triangles.push_back({faces[f][3 * t], faces[f][3 * t + 1], faces[f][3 * t + 2]});
      p.mesh.triangle_material.push_back(material);
    }
  }
  return p;
}

TEST(CrackNeighbours, PartsWithoutNeighboursAreGluedWhereTheirCapsMeet) {
  PartsScene scene;
  scene.interior_material = 1;
  scene.parts.push_back(box_between({-1, 0, 0}, {0, 1, 1}, {0}));     // its +x face is a cap
  scene.parts.push_back(box_between({0, 0, 0}, {1, 1, 1}, {1, 2}));   // -x against part 0; +y on part 2
  scene.parts.push_back(box_between({0, 1, 0}, {1, 1.5, 0.5}, {3}));  // -y: half of part 1's top
  scene.parts.push_back(box_between({5, 0, 0}, {6, 1, 1}, {0, 1}));   // caps that touch nothing
  const auto n = crack_neighbours(scene);
  ASSERT_EQ(n.size(), 4u);
  ASSERT_EQ(n[0].size(), 1u);
  EXPECT_EQ(n[0][0].part, 1);
  EXPECT_NEAR(n[0][0].area, 1.0, 1e-12);
  ASSERT_EQ(n[1].size(), 2u);
  EXPECT_EQ(n[1][0].part, 0);
  EXPECT_EQ(n[1][1].part, 2);
  EXPECT_NEAR(n[1][1].area, 0.5, 1e-12) << "the smaller side's cap area: part 2's base";
  EXPECT_TRUE(n[3].empty());
}

}  // namespace
}  // namespace shardkit::sim::detail
