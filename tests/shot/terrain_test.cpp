// The seed's fault-line terrain (examples/shot/terrain.h): its grid, its limits, its
// determinism, and the scenery GLB simulate loads.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "gltf_validator.h"
#include "shardkit/io/read_model.h"
#include "shardkit/io/write_gltf.h"
#include "terrain.h"

namespace shardkit::shot {
namespace {

TEST(Terrain, GridOfTheSeedsSizeWithItsEdgesAtZero) {
  Result<HeightField> f = fault_line_terrain({});
  ASSERT_TRUE(f.ok()) << f.error().message;
  ASSERT_EQ(f->points, 65);
  ASSERT_EQ(f->height.size(), 65u * 65u);
  EXPECT_EQ(f->position(0, 0).x, -32 * 0.96);
  EXPECT_EQ(f->position(64, 64).z, 32 * 0.96);
  EXPECT_NEAR(f->position(1, 0).x - f->position(0, 0).x, 0.96, 1e-12);
  EXPECT_EQ(f->position(32, 32).x, 0.0);
  int moved = 0;
  for (int j = 0; j < 65; ++j)
    for (int i = 0; i < 65; ++i) {
      const double h = f->position(i, j).y;
      const bool edge = i == 0 || j == 0 || i == 64 || j == 64;
      if (edge) {
        EXPECT_EQ(h, 0.0) << i << ", " << j;
      }
      EXPECT_GE(h, -2.0);
      EXPECT_LE(h, 2.0);
      moved += h != 0;
    }
  EXPECT_GT(moved, 60 * 60) << "800 faults move nearly every inner point";
  // Points opposite each other across the centre get complementary faults, so their
  // heights add up to the sum of every fault's step: the board has relief around an
  // offset, not around 0.
  double lo = 1e9, hi = -1e9;
  for (int j = 1; j < 64; ++j)
    for (int i = 1; i < 64; ++i) lo = std::min(lo, f->position(i, j).y), hi = std::max(hi, f->position(i, j).y);
  EXPECT_GT(hi - lo, 1.0) << "relief";
}

// Tight limits: many points are pushed back, and none is left on a limit (clamping
// would flatten them there).
TEST(Terrain, PushedBackInsideTheLimitsNeverClamped) {
  TerrainSettings s;
  s.min_height = -0.3, s.max_height = 0.3;
  Result<HeightField> f = fault_line_terrain(s);
  ASSERT_TRUE(f.ok());
  int near_limit = 0;
  for (double h : f->height) {
    EXPECT_GT(h, -0.3);
    EXPECT_LT(h, 0.3);
    near_limit += std::abs(std::abs(h) - 0.3) < 0.08;
  }
  EXPECT_GT(near_limit, 200) << "the limits were reached and pushed back from";
  int on_one_value = 0;
  for (double h : f->height) on_one_value += std::abs(h - 0.3) < 1e-12 || std::abs(h + 0.3) < 1e-12;
  EXPECT_EQ(on_one_value, 0);
}

TEST(Terrain, SameSeedSameHeightsOtherSeedOthers) {
  TerrainSettings s;
  const auto a = fault_line_terrain(s), b = fault_line_terrain(s);
  s.seed = 2;
  const auto c = fault_line_terrain(s);
  ASSERT_TRUE(a.ok() && b.ok() && c.ok());
  EXPECT_EQ(a->height, b->height);
  EXPECT_NE(a->height, c->height);
}

TEST(Terrain, BadSettingsAreInputErrors) {
  TerrainSettings s;
  s.points = 2;
  EXPECT_EQ(fault_line_terrain(s).error().message, "terrain: points must be 3 to 4097 a side");
  s = {};
  s.min_height = 1;
  EXPECT_EQ(fault_line_terrain(s).error().kind, ErrorKind::Input);
  s = {};
  s.fault_step = 5;
  EXPECT_EQ(fault_line_terrain(s).error().message, "terrain: the fault step must not exceed the height range");
}

// The scenery: 64 x 64 squares of two upward triangles, UVs over the board, a PNG
// texture; the GLB passes the validator and reads back as the same grid.
TEST(Terrain, SceneryGlbReadsBackAsTheGrid) {
  Result<HeightField> f = fault_line_terrain({});
  ASSERT_TRUE(f.ok());
  Result<Scenery> s = terrain_scenery(*f);
  ASSERT_TRUE(s.ok()) << s.error().message;
  EXPECT_EQ(s->mesh.positions.size(), 65u * 65u);
  ASSERT_EQ(s->mesh.triangles.size(), 2u * 64u * 64u);
  for (const auto& t : s->mesh.triangles) {
    const Vec3 a = s->mesh.positions[t[0]], b = s->mesh.positions[t[1]], c = s->mesh.positions[t[2]];
    EXPECT_GT(cross(b - a, c - a).y, 0) << "counter-clockwise seen from above";
  }
  ASSERT_EQ(s->images.size(), 1u);
  EXPECT_EQ(s->images[0].mime_type, "image/png");
  EXPECT_GT(s->images[0].bytes.size(), 1000u);
  const std::string path = test::test_output_dir("Terrain.Glb") + "/terrain.glb";
  PartsScene scene;
  scene.root_name = "terrain";
  scene.scenery.push_back(*s);
  ASSERT_TRUE(io::write_parts_scene(scene, path).ok());
  EXPECT_TRUE(test::PassesGltfValidator(path));
  Result<Model> back = io::read_model(path);
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(back->mesh.triangles.size(), 2u * 64u * 64u);
  EXPECT_TRUE(back->mesh.has_uvs());
  EXPECT_EQ(back->images.size(), 1u);
}

}  // namespace
}  // namespace shardkit::shot
