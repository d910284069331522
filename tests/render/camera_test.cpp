#include <gtest/gtest.h>

#include <cmath>

#include "particles_gpu.h"
#include "render_test_util.h"
#include "shardkit/render/camera.h"

namespace shardkit::render::test {
namespace {

Vec3 apply(const Mat4& m, Vec3 p) {
  const double w = m[3] * p.x + m[7] * p.y + m[11] * p.z + m[15];
  return Vec3{m[0] * p.x + m[4] * p.y + m[8] * p.z + m[12], m[1] * p.x + m[5] * p.y + m[9] * p.z + m[13],
              m[2] * p.x + m[6] * p.y + m[10] * p.z + m[14]} / w;
}

TEST(Camera, LookAtPutsTheTargetOnMinusZ) {
  const Mat4 view = look_at({1, 2, 3}, {1, 2, -1}, {0, 1, 0});
  const Vec3 t = apply(view, {1, 2, -1});
  EXPECT_NEAR(t.x, 0, 1e-12);
  EXPECT_NEAR(t.y, 0, 1e-12);
  EXPECT_NEAR(t.z, -4, 1e-12);
  // Looking straight down still gives a valid basis.
  const Mat4 down = look_at({0, 5, 0}, {0, 0, 0}, {0, 1, 0});
  EXPECT_NEAR(apply(down, {0, 0, 0}).z, -5, 1e-12);
}

TEST(Camera, ProjectionMapsNearAndFarToTheDepthRange) {
  Camera c;
  c.znear = 0.5;
  c.zfar = 50;
  const Mat4 p = projection_matrix(c, 2);
  EXPECT_NEAR(apply(p, {0, 0, -0.5}).z, -1, 1e-12);
  EXPECT_NEAR(apply(p, {0, 0, -50}).z, 1, 1e-12);
  // The top of the vertical fov lands on y = 1.
  EXPECT_NEAR(apply(p, {0, std::tan(c.yfov / 2) * 3, -3}).y, 1, 1e-12);
  c.zfar = 0;  // infinite
  EXPECT_NEAR(apply(projection_matrix(c, 2), {0, 0, -1e9}).z, 1, 1e-6);
}

TEST(Camera, AutoCameraFramesEveryFrameOfTheAnimation) {
  RenderInput input = unit_sphere_scene();
  input.track.frames = 2;
  input.track.pieces.push_back({"part_000", {{0, 0, 0}, {10, 0, 0}}, {Quat{}, Quat{}}});
  const Sphere bounds = animation_bounds(input);
  EXPECT_NEAR(bounds.centre.x, 5, 1e-9);
  EXPECT_NEAR(bounds.radius, 6, 1e-9);
  const Camera c = auto_camera(input, 16.0 / 9.0, 0.8);
  const Vec3 dir = normalized(c.eye - c.target);
  const Vec3 want = normalized(kAutoDirection);
  EXPECT_NEAR(dot(dir, want), 1, 1e-12);
  // The bounding sphere's angular radius fits the smaller half-fov (vertical here).
  EXPECT_NEAR(std::asin(bounds.radius / length(c.eye - c.target)), 0.4 / 1.0, 0.03);
  EXPECT_LT(c.znear, length(c.eye - c.target) - bounds.radius);
  EXPECT_GT(c.zfar, length(c.eye - c.target) + bounds.radius);
}

TEST(Camera, SceneCameraLooksDownLocalMinusZ) {
  SceneCamera s;
  s.position = {0, 0, 5};
  const double h = std::sqrt(0.5);
  s.rotation = {0, h, 0, h};  // 90 degrees about +y: -z turns to -x
  const Camera c = scene_camera(s);
  EXPECT_NEAR(c.target.x, -1, 1e-12);
  EXPECT_NEAR(c.target.z, 5, 1e-12);
  EXPECT_NEAR(c.up.y, 1, 1e-12);
}

TEST(Particles, SortedBackToFrontStably) {
  Track track;
  track.frames = 1;
  ParticleSnapshot s;
  s.position = {{0, 0, 0}, {0, 0, -5}, {1, 0, 0}, {0, 0, 2}};
  s.color = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}};
  s.size = {1, 1, 1, 1};
  s.alpha = {1, 1, 1, 0};  // invisible: dropped
  track.groups.push_back({"g", {s}});
  const auto sorted = sorted_particles(track, 0, {0, 0, 10}, {0, 0, -1});
  ASSERT_EQ(sorted.size(), 3u);
  EXPECT_EQ(sorted[0].color[1], 1.0f);  // z = -5: farthest
  EXPECT_EQ(sorted[1].color[0], 1.0f);  // z = 0 and x = 1 tie: input order kept
  EXPECT_EQ(sorted[2].color[2], 1.0f);
  EXPECT_TRUE(sorted_particles(track, 3, {0, 0, 10}, {0, 0, -1}).empty());
}

}  // namespace
}  // namespace shardkit::render::test
