// The shot's ships (examples/shot/ship.h) and the converter from a level to a shot
// (examples/shot/level_shot.h).
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "level_shot.h"
#include "shardkit/sim/script.h"
#include "ship.h"

namespace shardkit::shot {
namespace {

constexpr EnemyType kTypes[] = {EnemyType::Interceptor, EnemyType::Fighter, EnemyType::Boss};

double cross2(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }

// Each outline turns counter-clockwise about the origin without doubling back, so fans
// from it triangulate the slab.
TEST(Ship, OutlinesAreStarShapedAboutTheOrigin) {
  for (EnemyType type : kTypes) {
    const std::vector<Vec2> o = ship_outline(type);
    ASSERT_GE(o.size(), 8u);
    for (std::size_t i = 0; i < o.size(); ++i)
      EXPECT_GT(cross2(o[i], o[(i + 1) % o.size()]), 0) << enemy_type_name(type) << " vertex " << i;
  }
}

// Closed and consistently wound (every edge used once each way), outward (a positive
// volume: that of the slab plus the canopy), two materials, UVs on every corner.
TEST(Ship, IsAClosedOutwardMeshWithHullAndCanopyMaterialsAndUvs) {
  for (EnemyType type : kTypes) {
    const Model m = ship_model(type);
    const Mesh& mesh = m.mesh;
    ASSERT_EQ(m.materials.size(), 2u);
    EXPECT_EQ(m.materials[1].name, "canopy");
    ASSERT_EQ(mesh.triangle_material.size(), mesh.triangles.size());
    ASSERT_EQ(mesh.corner_uvs.size(), 3 * mesh.triangles.size());
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> edges;
    double volume = 0;
    std::size_t canopy = 0;
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
      const auto& tri = mesh.triangles[t];
      for (int k = 0; k < 3; ++k) ++edges[{tri[k], tri[(k + 1) % 3]}];
      volume += dot(mesh.positions[tri[0]], cross(mesh.positions[tri[1]], mesh.positions[tri[2]])) / 6;
      canopy += mesh.triangle_material[t] == 1;
    }
    for (const auto& [edge, count] : edges) {
      EXPECT_EQ(count, 1) << "edge used twice the same way";
      EXPECT_EQ(edges.count({edge.second, edge.first}), 1u) << "an open edge";
    }
    // The slab alone: the outline's area (a fan of triangles about the origin) times
    // its thickness; the canopy adds a little.
    const std::vector<Vec2> o = ship_outline(type);
    double area = 0;
    for (std::size_t i = 0; i < o.size(); ++i) area += cross2(o[i], o[(i + 1) % o.size()]) / 2;
    EXPECT_GT(volume, area * ship_thickness(type));
    EXPECT_LT(volume, area * ship_thickness(type) * 1.2);
    EXPECT_EQ(canopy, o.size()) << "the canopy's dome: one fan";
  }
}

std::vector<Level> levels_of(const std::string& text) {
  Result<std::vector<Level>> levels = parse_levels(text, "test.lvl");
  EXPECT_TRUE(levels.ok()) << (levels.ok() ? "" : levels.error().message);
  return levels.ok() ? *levels : std::vector<Level>{};
}

const char* kTwoLevels =
    "level\n"
    "  fighter 2, 1.5, -20, 0, 0, 9, none\n"
    "  interceptor -3, 1, -18, 1, 0, 10, short\n"
    "  nextlevel\n"
    "end\n"
    "level\n"
    "  boss 0, 2.5, -28, 0, 0, 8, normal\n"
    "end\n"
    "level\n"
    "  fighter 0, 0, -10, 0, 0, 5, wave\n"
    "end\n";

// Delays add up from enemy to enemy and across `nextlevel`, in time units of 10 ms;
// the level's frame scrolls at 4 units a second, so a ship launched at L waits at
// p - (0, 0, 4 L) and flies at v - (0, 0, 4); its hit comes hit_after later.
TEST(LevelShot, LaunchesFollowTheDelaysAndNextLevelInTheScrollingFrame) {
  Result<ShotPlan> plan = plan_shot(levels_of(kTwoLevels), {}, "test.lvl");
  ASSERT_TRUE(plan.ok()) << plan.error().message;
  ASSERT_EQ(plan->ships.size(), 3u) << "level 1 and the level its nextlevel asks for, not level 3";
  const double launch[] = {0, 0.5, 1.5};
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_DOUBLE_EQ(plan->ships[k].launch, launch[k]);
    EXPECT_DOUBLE_EQ(plan->ships[k].hit, launch[k] + 1.5);
  }
  EXPECT_EQ(plan->ships[1].type, EnemyType::Interceptor);
  EXPECT_EQ(plan->ships[1].line, 3);
  EXPECT_EQ(plan->ships[1].start, (Vec3{-3, 1, -20}));
  EXPECT_EQ(plan->ships[1].velocity, (Vec3{1, 0, 6}));
  EXPECT_DOUBLE_EQ(plan->duration, 3 + 2);

  ShotSettings third;
  third.first_level = 2;
  third.time_unit = 0.001;
  Result<ShotPlan> other = plan_shot(levels_of(kTwoLevels), third, "test.lvl");
  ASSERT_TRUE(other.ok());
  ASSERT_EQ(other->ships.size(), 1u);
  EXPECT_DOUBLE_EQ(other->ships[0].launch, 0.4);

  third.first_level = 3;
  EXPECT_EQ(plan_shot(levels_of(kTwoLevels), third, "test.lvl").error().message,
            "level 4 does not exist: the file has 3");
  EXPECT_EQ(plan_shot(levels_of("level\nend\n"), {}, "e.lvl").error().message, "level 1 has no enemy");
}

// Each ship's seeds lie inside it (its outline, the slab's middle), as many as its
// type asks for; the same seed gives the same seeds and another seed others.
TEST(LevelShot, SeedsLieInsideTheirShipsAndFollowTheSeed) {
  Result<ShotPlan> plan = plan_shot(levels_of(kTwoLevels), {}, "test.lvl");
  ASSERT_TRUE(plan.ok());
  ASSERT_EQ(plan->seeds.size(), std::size_t(seeds_for(EnemyType::Fighter) + seeds_for(EnemyType::Interceptor) +
                                            seeds_for(EnemyType::Boss)));
  std::size_t next = 0;
  for (const ShipPlan& ship : plan->ships) {
    EXPECT_GE(ship.seeds, 20);
    EXPECT_LE(ship.seeds, 40);
    const std::vector<Vec2> o = ship_outline(ship.type);
    for (int k = 0; k < ship.seeds; ++k) {
      const Vec3 local = plan->seeds[next++] - ship.start;
      EXPECT_LE(std::fabs(local.y), 0.4 * ship_thickness(ship.type) + 1e-12);
      bool in = false;  // even-odd
      for (std::size_t i = 0, j = o.size() - 1; i < o.size(); j = i++)
        if ((o[i].y > local.z) != (o[j].y > local.z) &&
            local.x < o[i].x + (local.z - o[i].y) * (o[j].x - o[i].x) / (o[j].y - o[i].y))
          in = !in;
      EXPECT_TRUE(in) << enemy_type_name(ship.type) << " seed " << k;
    }
  }
  ShotSettings other;
  other.seed = 2;
  EXPECT_EQ(plan_shot(levels_of(kTwoLevels), {}, "test.lvl")->seeds, plan->seeds);
  EXPECT_NE(plan_shot(levels_of(kTwoLevels), other, "test.lvl")->seeds, plan->seeds);
}

// The fleet holds every ship where it waits, hull materials by type plus one canopy;
// the script is one simulate parses, with one camera and both groups.
TEST(LevelShot, TheFleetAndTheScriptAreWhatTheToolsRead) {
  Result<ShotPlan> plan = plan_shot(levels_of(kTwoLevels), {}, "test.lvl");
  ASSERT_TRUE(plan.ok());
  std::size_t triangles = 0;
  for (const ShipPlan& ship : plan->ships) triangles += ship_model(ship.type).mesh.triangles.size();
  EXPECT_EQ(plan->fleet.mesh.triangles.size(), triangles);
  ASSERT_EQ(plan->fleet.materials.size(), 4u);
  EXPECT_EQ(plan->fleet.materials[0].name, "fighter_hull");
  EXPECT_EQ(plan->fleet.materials[1].name, "canopy");
  EXPECT_EQ(plan->fleet.materials[2].name, "interceptor_hull");
  EXPECT_EQ(plan->fleet.materials[3].name, "boss_hull");
  Result<sim::Script> script = sim::parse_script(plan->script, "shot.txt");
  ASSERT_TRUE(script.ok()) << script.error().message << "\n" << plan->script;
  EXPECT_EQ(script->frames, 150) << "5 s at 30 fps";
  ASSERT_EQ(script->cameras.size(), 1u);
  EXPECT_EQ(script->cameras[0].name, "game");
  ASSERT_EQ(script->groups.size(), 2u);
  EXPECT_EQ(script->groups[0].name, "pieces");
  EXPECT_EQ(script->groups[1].name, "smoke");
  EXPECT_NE(plan->script.find("Pieces(2.0, false)"), std::string::npos) << "smoke only from loose pieces";
  EXPECT_EQ(seeds_text({{1, -0.5, 2.25}, {0.12345, 0, -3}}), "1 -0.5 2.25\n0.1235 0 -3\n");
}

}  // namespace
}  // namespace shardkit::shot
