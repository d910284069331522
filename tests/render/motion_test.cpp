// The Vector AOV against analytic screen motion, --motion-blur's beauty against the
// analytic coverage of a moving square, and the one-sample forward pass against the
// deferred one.
#include <gtest/gtest.h>

#include <cmath>

#include "render_test_util.h"

namespace shardkit::render::test {
namespace {

using shardkit::test::cube_mesh;

constexpr int kSize = 200;
constexpr double kDistance = 5, kFov = 0.8;

// Pixels per world unit on the plane z = 0 seen by camera_on_z(kDistance, kFov).
double pixels_per_unit() { return kSize / (2 * kDistance * std::tan(kFov / 2)); }

// A 2 x 2 plate whose front face lies in z = 0, facing the camera.
RenderInput plate(double half = 1) {
  return scene_of({make_part(cube_mesh({-half, -half, -0.1}, {half, half, 0}), {0, 0, -0.05}, "part_000")});
}

Quat about_z(double angle) { return {0, 0, std::sin(angle / 2), std::cos(angle / 2)}; }

RenderSettings with_vectors(int samples) {
  RenderSettings s = square(kSize, samples);
  s.vectors = true;
  return s;
}

// The motion stored for pixel (x, y): {X, Y, Z, W}.
std::array<double, 4> vector_at(const FrameImage& im, int x, int y) {
  const std::size_t i = pixel(im, x, y) * 4;
  return {im.motion[i], im.motion[i + 1], im.motion[i + 2], im.motion[i + 3]};
}

// Translated by a different amount before and after the frame, up and to the right:
// X, Y is the step from the previous frame, Z, W the step to the next, in pixels,
// y counted up (Blender's and Nuke's convention, though the rows run down).
TEST(MotionVectors, TranslationInPixelsAFrameWithYUp) {
  RenderInput input = plate();
  input.track.frames = 3;
  input.track.pieces.push_back({"part_000", {{-0.3, -0.15, -0.05}, {0, 0, -0.05}, {0.6, 0.3, -0.05}}, {}});
  auto renderer = make_renderer(with_vectors(4));
  ASSERT_TRUE(renderer);
  ASSERT_TRUE(renderer->load(input, {}).ok());
  Result<FrameImage> image = renderer->render(1, camera_on_z(kDistance, kFov));
  ASSERT_TRUE(image.ok()) << image.error().message;
  ASSERT_EQ(image->motion.size(), std::size_t(kSize * kSize * 4));
  const double k = pixels_per_unit();
  int checked = 0;
  for (int y = 0; y < kSize; y += 3)
    for (int x = 0; x < kSize; x += 3) {
      const auto v = vector_at(*image, x, y);
      if (image->id[pixel(*image, x, y)] == 0) {
        EXPECT_EQ(v, (std::array<double, 4>{0, 0, 0, 0})) << "background at " << x << ", " << y;
        continue;
      }
      ++checked;
      EXPECT_NEAR(v[0], 0.3 * k, 1e-3) << x << ", " << y;
      EXPECT_NEAR(v[1], 0.15 * k, 1e-3) << x << ", " << y;
      EXPECT_NEAR(v[2], 0.6 * k, 1e-3) << x << ", " << y;
      EXPECT_NEAR(v[3], 0.3 * k, 1e-3) << x << ", " << y;
    }
  EXPECT_GT(checked, 800);  // the plate is about 95 pixels wide
  // The first frame has no previous one: the track holds there, so X, Y is 0.
  Result<FrameImage> first = renderer->render(0, camera_on_z(kDistance, kFov));
  ASSERT_TRUE(first.ok());
  const auto v0 = vector_at(*first, kSize / 2 - 20, kSize / 2);
  EXPECT_EQ(v0[0], 0.0);
  EXPECT_NEAR(v0[2], 0.3 * k, 1e-3);
}

// Turning about the viewing axis: the pixel at q (from the image centre, y up) came
// from R(-a) q and goes to R(b) q.
TEST(MotionVectors, RotationAboutTheViewingAxis) {
  RenderInput input = plate(3);
  const double a = 0.1, b = 0.2;
  input.track.frames = 3;
  input.track.pieces.push_back({"part_000", {{0, 0, -0.05}, {0, 0, -0.05}, {0, 0, -0.05}},
                                {about_z(-a), Quat{}, about_z(b)}});
  auto renderer = make_renderer(with_vectors(1));
  ASSERT_TRUE(renderer);
  ASSERT_TRUE(renderer->load(input, {}).ok());
  Result<FrameImage> image = renderer->render(1, camera_on_z(kDistance, kFov));
  ASSERT_TRUE(image.ok()) << image.error().message;
  auto turned = [](double angle, double x, double y) {
    return std::array<double, 2>{std::cos(angle) * x - std::sin(angle) * y, std::sin(angle) * x + std::cos(angle) * y};
  };
  int checked = 0;
  for (int y = 10; y < kSize - 10; y += 7)
    for (int x = 10; x < kSize - 10; x += 7) {
      ASSERT_EQ(image->id[pixel(*image, x, y)], 1u);  // the plate fills the view
      const double qx = x + 0.5 - kSize / 2.0, qy = kSize / 2.0 - (y + 0.5);
      const auto before = turned(-a, qx, qy), after = turned(b, qx, qy);
      const auto v = vector_at(*image, x, y);
      const double tolerance = 1e-3 + 1e-5 * std::hypot(qx, qy);
      EXPECT_NEAR(v[0], qx - before[0], tolerance) << x << ", " << y;
      EXPECT_NEAR(v[1], qy - before[1], tolerance) << x << ", " << y;
      EXPECT_NEAR(v[2], after[0] - qx, tolerance) << x << ", " << y;
      EXPECT_NEAR(v[3], after[1] - qy, tolerance) << x << ", " << y;
      ++checked;
    }
  EXPECT_GT(checked, 500);
}

ParticleSnapshot snapshot_of(std::vector<std::uint64_t> ids, std::vector<Vec3> at, std::vector<Vec3> velocity) {
  ParticleSnapshot s;
  const std::size_t n = ids.size();
  s.id = std::move(ids);
  s.position = std::move(at);
  s.velocity = std::move(velocity);
  s.color.assign(n, {1, 1, 1});
  s.age.assign(n, 0);
  s.size.assign(n, 0.4);
  s.alpha.assign(n, 1);
  return s;
}

// A particle's vector comes from where its id is at the neighbouring frames; one
// born this frame goes back along its velocity. Only where its sprite is at least
// half opaque: the soft rim keeps the background's 0.
TEST(MotionVectors, ParticlesFromTheirIdsOrTheirVelocity) {
  RenderInput input;
  input.track.frames = 3;
  input.track.fps = 30;
  const Vec3 v8{0, 3, 0};
  input.track.groups.push_back(
      {"dust",
       {snapshot_of({7}, {{-0.2, 0, 0}}, {{}}), snapshot_of({7, 8}, {{0, 0, 0}, {0, 1, 0}}, {{}, v8}),
        snapshot_of({7, 8}, {{0.5, 0, 0}, {0, 1.1, 0}}, {{}, v8})}});
  auto renderer = make_renderer(with_vectors(4));
  ASSERT_TRUE(renderer);
  ASSERT_TRUE(renderer->load(input, {}).ok());
  Result<FrameImage> image = renderer->render(1, camera_on_z(kDistance, kFov));
  ASSERT_TRUE(image.ok()) << image.error().message;
  const double k = pixels_per_unit();
  const auto v7 = vector_at(*image, kSize / 2, kSize / 2);
  EXPECT_NEAR(v7[0], 0.2 * k, 1e-3);
  EXPECT_NEAR(v7[1], 0, 1e-3);
  EXPECT_NEAR(v7[2], 0.5 * k, 1e-3);
  EXPECT_NEAR(v7[3], 0, 1e-3);
  const int row8 = int(kSize / 2 - k);  // y = 1 is k pixels above the centre
  const auto at8 = vector_at(*image, kSize / 2, row8);
  EXPECT_NEAR(at8[1], 3.0 / 30 * k, 1e-3) << "from its velocity: not there the frame before";
  EXPECT_NEAR(at8[3], 0.1 * k, 1e-3) << "to where its id is next";
  // 0.2 units from the centre is the sprite's edge (alpha 0 there).
  const auto rim = vector_at(*image, kSize / 2 + int(0.19 * k), kSize / 2);
  EXPECT_EQ(rim, (std::array<double, 4>{0, 0, 0, 0}));
}

// A 1 x 1 square moving 1 unit a frame along x, shutter 0.5, one sample a pixel: a
// pixel centre at u units from the frame's position is covered while |u - t| <= 0.5
// for t in [-0.25, 0.25], so its alpha is the length of that overlap over 0.5. The
// id, Z and vectors stay the frame's own.
TEST(MotionBlur, MovingSquareMatchesItsAnalyticCoverage) {
  RenderInput input = plate(0.5);
  input.track.frames = 3;
  input.track.pieces.push_back({"part_000", {{-1, 0, -0.05}, {0, 0, -0.05}, {1, 0, -0.05}}, {}});
  RenderSettings settings = square(kSize, 1);
  settings.motion_blur = 0.5;
  settings.motion_samples = 64;
  auto blurred = make_renderer(settings);
  auto sharp = make_renderer(square(kSize, 1));
  ASSERT_TRUE(blurred && sharp);
  ASSERT_TRUE(blurred->load(input, {}).ok() && sharp->load(input, {}).ok());
  Result<FrameImage> b = blurred->render(1, camera_on_z(kDistance, kFov));
  Result<FrameImage> s = sharp->render(1, camera_on_z(kDistance, kFov));
  ASSERT_TRUE(b.ok() && s.ok());
  EXPECT_EQ(b->id, s->id);
  EXPECT_EQ(b->depth, s->depth);
  const double k = pixels_per_unit();
  const int y = kSize / 2;
  int partly = 0;
  for (int x = 0; x < kSize; ++x) {
    const double u = (x + 0.5 - kSize / 2.0) / k;
    const double overlap = std::max(0.0, std::min(u + 0.5, 0.25) - std::max(u - 0.5, -0.25));
    const double coverage = overlap / 0.5;
    const std::size_t i = pixel(*b, x, y) * 4;
    EXPECT_NEAR(b->rgba[i + 3], coverage, 1.0 / 64 + 1e-6) << "x " << x << ", u " << u;
    partly += coverage > 0.05 && coverage < 0.95;
    if (coverage == 1) {
      EXPECT_NEAR(b->rgba[i], s->rgba[i], 1e-6) << "fully covered: the sharp colour";
    }
  }
  EXPECT_GT(partly, int(0.4 * k)) << "the blurred edges span half a unit each";
  Result<FrameImage> again = blurred->render(1, camera_on_z(kDistance, kFov));
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(again->rgba, b->rgba) << "deterministic";
}

// At one sample the forward pass (lit as drawn) and the deferred one (G-buffer, then
// lighting) describe the same surfaces: the same ids, Z and vectors to float
// rounding, normals within the G-buffer's 16-bit encoding, colour within what its
// 8-bit sqrt base colour loses.
TEST(Shading, ForwardAndDeferredAgreeAtOneSample) {
  RenderInput input = unit_sphere_scene();
  input.track.frames = 3;
  input.track.pieces.push_back({"part_000", {{-0.1, 0, 0}, {0, 0, 0}, {0, 0.2, 0}}, {about_z(-0.2), Quat{}, about_z(0.3)}});
  FrameImage images[2];
  for (int k = 0; k < 2; ++k) {
    RenderSettings settings = with_vectors(1);
    settings.shading = k == 0 ? Shading::Forward : Shading::Deferred;
    auto renderer = make_renderer(settings);
    ASSERT_TRUE(renderer);
    ASSERT_TRUE(renderer->load(input, {}).ok());
    Result<FrameImage> image = renderer->render(1, camera_on_z(kDistance, kFov));
    ASSERT_TRUE(image.ok()) << image.error().message;
    images[k] = *image;
  }
  const FrameImage &forward = images[0], &deferred = images[1];
  ASSERT_EQ(forward.id, deferred.id);
  int on_sphere = 0;
  for (std::size_t i = 0; i < forward.id.size(); ++i) {
    if (forward.id[i] == 0) {
      EXPECT_TRUE(std::isinf(forward.depth[i]));
      continue;
    }
    ++on_sphere;
    EXPECT_NEAR(forward.depth[i], deferred.depth[i], 1e-5 * deferred.depth[i]) << i;
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(forward.normal[i * 3 + c], deferred.normal[i * 3 + c], 2e-3) << i;
    for (int c = 0; c < 4; ++c) EXPECT_NEAR(forward.motion[i * 4 + c], deferred.motion[i * 4 + c], 2e-3) << i;
    for (int c = 0; c < 4; ++c) EXPECT_NEAR(forward.rgba[i * 4 + c], deferred.rgba[i * 4 + c], 0.01) << i;
  }
  EXPECT_GT(on_sphere, 5000);
  EXPECT_NE(forward.rgba, deferred.rgba) << "the two paths both ran: their rounding differs";
}

// A renderer handed back an image it filled writes only the background that moved
// (FrameImage::background): each frame, into one image reused in any order, and into
// an image another renderer filled with another background, must hold what a fresh
// image gets, bit for bit, in every array.
TEST(ReusedImages, HoldWhatFreshOnesDo) {
  RenderInput input = unit_sphere_scene();
  input.track.frames = 3;
  input.track.pieces.push_back({"part_000", {{-1.2, 0.3, 0}, {0, 0, 0}, {1.0, -0.4, 0}}, {about_z(-0.2), Quat{}, about_z(0.3)}});
  for (int samples : {1, 4}) {
    RenderSettings settings = with_vectors(samples);
    settings.position = true;
    settings.background = {0.2, 0.4, 0.6, 0.5};
    RenderSettings other = settings;
    other.background = {0.9, 0.1, 0.1, 1};
    auto renderer = make_renderer(settings);
    auto another = make_renderer(other);
    ASSERT_TRUE(renderer && another);
    ASSERT_TRUE(renderer->load(input, {}).ok() && another->load(input, {}).ok());
    const Camera camera = camera_on_z(kDistance, kFov);
    FrameImage reused;
    ASSERT_TRUE(another->render_into(2, camera, reused).ok());
    for (int frame : {0, 2, 1, 0, 2}) {
      ASSERT_TRUE(renderer->render_into(frame, camera, reused).ok());
      Result<FrameImage> fresh = renderer->render(frame, camera);
      ASSERT_TRUE(fresh.ok());
      EXPECT_EQ(reused.rgba, fresh->rgba) << samples << " samples, frame " << frame;
      EXPECT_EQ(reused.normal, fresh->normal) << samples << " samples, frame " << frame;
      EXPECT_EQ(reused.position, fresh->position) << samples << " samples, frame " << frame;
      EXPECT_EQ(reused.motion, fresh->motion) << samples << " samples, frame " << frame;
      EXPECT_EQ(reused.id, fresh->id) << samples << " samples, frame " << frame;
      EXPECT_EQ(reused.depth, fresh->depth) << samples << " samples, frame " << frame;
    }
  }
}

}  // namespace
}  // namespace shardkit::render::test
