#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>
#include <thread>

#include "render_test_util.h"

namespace shardkit::render::test {
namespace {

using shardkit::test::cube_mesh;

// The projected disc of a unit sphere seen from `d` with vertical fov `fov` in an
// image `h` pixels high: angular radius asin(1/d).
double disc_area_px(double d, double fov, int h) {
  const double r = std::tan(std::asin(1 / d)) / std::tan(fov / 2) * h / 2;
  return std::numbers::pi * r * r;
}

TEST(Renderer, SphereSilhouetteDepthAndNormal) {
  auto renderer = make_renderer(square(256, 1));
  ASSERT_TRUE(renderer);
  ASSERT_TRUE(renderer->load(unit_sphere_scene(), {}).ok());
  const double d = 4, fov = 0.8;
  Result<FrameImage> image = renderer->render(0, camera_on_z(d, fov));
  ASSERT_TRUE(image.ok()) << image.error().message;
  ASSERT_EQ(image->id.size(), 256u * 256u);
  const double expected = disc_area_px(d, fov, 256);
  EXPECT_NEAR(double(count_ids(*image, 1)), expected, expected * 0.01);
  const std::size_t c = pixel(*image, 128, 128);
  EXPECT_EQ(image->id[c], 1u);
  EXPECT_NEAR(image->depth[c], d - 1, 1e-3);
  EXPECT_NEAR(image->normal[c * 3 + 0], 0, 0.01);
  EXPECT_NEAR(image->normal[c * 3 + 1], 0, 0.01);
  EXPECT_NEAR(image->normal[c * 3 + 2], 1, 1e-3);
  EXPECT_GT(image->rgba[c * 4 + 0], 0.05f);  // lit
  EXPECT_EQ(image->rgba[c * 4 + 3], 1.0f);
  // The corner is background: nothing drawn.
  EXPECT_EQ(image->id[0], 0u);
  EXPECT_TRUE(std::isinf(image->depth[0]));
  EXPECT_EQ(image->normal[0], 0.0f);
  EXPECT_EQ(image->rgba[3], 0.0f);
}

TEST(Renderer, SilhouetteMatchesUnderMsaaAndIdAgreesWithDepth) {
  auto renderer = make_renderer(square(256, 4));
  ASSERT_TRUE(renderer);
  EXPECT_GE(renderer->samples(), 4);
  ASSERT_TRUE(renderer->load(unit_sphere_scene(), {}).ok());
  Result<FrameImage> image = renderer->render(0, camera_on_z(4, 0.8));
  ASSERT_TRUE(image.ok()) << image.error().message;
  const double expected = disc_area_px(4, 0.8, 256);
  EXPECT_NEAR(double(count_ids(*image, 1)), expected, expected * 0.01);
  double coverage = 0;
  int partial = 0;
  for (std::size_t i = 0; i < image->id.size(); ++i) {
    const float a = image->rgba[i * 4 + 3];
    coverage += a;
    partial += a > 0 && a < 1;
    // id, Z and normal come from one sample: background exactly where id is 0.
    EXPECT_EQ(image->id[i] == 0, std::isinf(image->depth[i])) << i;
    if (image->id[i] != 0) {
      const float* n = &image->normal[i * 3];
      EXPECT_NEAR(std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]), 1.0, 1e-3);
    }
  }
  EXPECT_GT(partial, 100);  // anti-aliased edge
  EXPECT_NEAR(coverage, expected, expected * 0.01);
}

// A plane facing the camera: Z is depth along the viewing axis (camera-space z, as
// Nuke's ZDefocus takes it), the same for every pixel; normal +z.
TEST(Renderer, PlaneFacingTheCamera) {
  const int size = 128;
  auto renderer = make_renderer(square(size, 1));
  ASSERT_TRUE(renderer);
  ASSERT_TRUE(renderer->load(scene_of({make_part(cube_mesh({-10, -10, -1}, {10, 10, 0}), {0, 0, -0.5}, "part_000")}),
                             {}).ok());
  const double d = 3, fov = 0.9;
  Result<FrameImage> image = renderer->render(0, camera_on_z(d, fov));
  ASSERT_TRUE(image.ok()) << image.error().message;
  EXPECT_EQ(count_ids(*image, 1), std::size_t(size * size));
  for (int y = 0; y < size; y += 7)
    for (int x = 0; x < size; x += 5) {
      const std::size_t i = pixel(*image, x, y);
      EXPECT_NEAR(image->depth[i], d, 2e-4 * d) << "pixel " << x << ", " << y;
      EXPECT_NEAR(image->normal[i * 3 + 2], 1.0, 1e-5);
    }
}

// P is the surface point each pixel sees: on a unit sphere at the origin |P| = 1, P
// lies on the pixel's view ray at depth Z, and the background's P is 0.
TEST(Renderer, PositionsLieOnTheSurfaceAndOnTheViewRay) {
  const int size = 64;
  auto renderer = make_renderer(square(size, 4));
  ASSERT_TRUE(renderer);
  ASSERT_TRUE(renderer->load(unit_sphere_scene(), {}).ok());
  const double d = 3;
  Result<FrameImage> image = renderer->render(0, camera_on_z(d, 0.9));
  ASSERT_TRUE(image.ok()) << image.error().message;
  ASSERT_EQ(image->position.size(), std::size_t(size * size * 3));
  int on_sphere = 0;
  for (std::size_t i = 0; i < image->id.size(); ++i) {
    const Vec3 p{image->position[i * 3], image->position[i * 3 + 1], image->position[i * 3 + 2]};
    if (image->id[i] == 0) {
      EXPECT_EQ(length(p), 0.0) << i;
      continue;
    }
    ++on_sphere;
    // Z from the pixel's picked sample, P on the ray through its centre: off the
    // surface by at most the sphere's slope times a sample's offset.
    EXPECT_NEAR(length(p), 1.0, 0.02) << i;
    EXPECT_NEAR(d - p.z, image->depth[i], 1e-5) << "P's camera-space depth is Z";
    const int x = int(i % size), y = int(i / size);
    const double t = std::tan(0.45), along = image->depth[i];
    EXPECT_NEAR(p.x, ((x + 0.5) / size * 2 - 1) * t * along, 1e-4) << i;
    EXPECT_NEAR(p.y, (1 - (y + 0.5) / size * 2) * t * along, 1e-4) << i;
  }
  EXPECT_GT(on_sphere, size * size / 4);
}

// A plane through the origin tilted by a about x, seen from (0, 0, d): the ray through
// a pixel at height y' = ndc.y tan(fov/2) meets it at camera-space depth
// d cos a / (cos a + y' sin a) (its top leans towards the camera).
TEST(Renderer, PlanarZOfATiltedPlane) {
  const int size = 96;
  auto renderer = make_renderer(square(size, 1));  // one sample: Z at the pixel centre
  ASSERT_TRUE(renderer);
  const double a = 0.5, c = std::cos(a), s = std::sin(a);
  Mesh plane = cube_mesh({-10, -10, -0.2}, {10, 10, 0});
  for (Vec3& p : plane.positions) p = Vec3{p.x, c * p.y - s * p.z, s * p.y + c * p.z};
  ASSERT_TRUE(renderer->load(scene_of({make_part(plane, {0, 0, 0}, "part_000")}), {}).ok());
  const double d = 3, fov = 0.9, t = std::tan(fov / 2);
  Result<FrameImage> image = renderer->render(0, camera_on_z(d, fov));
  ASSERT_TRUE(image.ok()) << image.error().message;
  for (int y = 1; y < size; y += 6)
    for (int x = 2; x < size; x += 9) {
      const double yv = (1 - (y + 0.5) / size * 2) * t;
      EXPECT_NEAR(image->depth[pixel(*image, x, y)], d * c / (c + yv * s), 5e-4 * d) << "pixel " << x << ", " << y;
    }
}

RenderInput two_cubes() {
  return scene_of({make_part(cube_mesh({-1.5, -0.5, -0.5}, {-0.5, 0.5, 0.5}), {-1, 0, 0}, "part_000"),
                   make_part(cube_mesh({0.5, -0.5, -0.5}, {1.5, 0.5, 0.5}), {1, 0, 0}, "part_001")});
}

TEST(Renderer, IdMaskOfTwoPartsSideBySide) {
  for (int samples : {1, 4}) {
    auto renderer = make_renderer(square(200, samples));
    ASSERT_TRUE(renderer);
    ASSERT_TRUE(renderer->load(two_cubes(), {}).ok());
    Result<FrameImage> image = renderer->render(0, camera_on_z(6, 0.8));
    ASSERT_TRUE(image.ok()) << image.error().message;
    const std::size_t left = count_ids(*image, 1), right = count_ids(*image, 2);
    EXPECT_GT(left, 1000u);
    // Mirror images, up to the rasteriser's top-left rule on edges through pixel
    // centres; with MSAA a 2-2 split of a pixel's samples goes to the first sample,
    // which can move an edge by one column.
    EXPECT_NEAR(double(left), double(right), double(left) * (samples == 1 ? 0.01 : 0.05)) << samples;
    EXPECT_EQ(count_ids(*image, 3), 0u);
    for (int y = 0; y < 200; ++y)
      for (int x = 0; x < 200; ++x) {
        const std::uint32_t id = image->id[pixel(*image, x, y)];
        if (id != 0) {
          EXPECT_EQ(id, x < 100 ? 1u : 2u) << x << "," << y;  // left of the image is part 0
        }
      }
  }
}

// Where two parts of different colours meet, MSAA pixels mix both: the shading pass
// lights the second surface of a pixel too, not just the picked one.
TEST(Renderer, EdgeBetweenTwoColouredPartsIsAntialiased) {
  RenderInput input = scene_of({make_part(cube_mesh({-1, -1, -0.5}, {0, 1, 0.5}), {-0.5, 0, 0}, "part_000"),
                                make_part(cube_mesh({0, -1, -0.5}, {1, 1, 0.5}), {0.5, 0, 0}, "part_001")});
  input.scene.materials[0].base_color = {1, 0, 0, 1};
  input.scene.materials.push_back(Material{.name = "blue", .base_color = {0, 0, 1, 1}});
  Mesh& right = input.scene.parts[1].mesh;
  right.triangle_material.assign(right.triangles.size(), 1);
  for (int samples : {1, 4}) {
    auto renderer = make_renderer(square(101, samples));  // odd: the seam runs through column 50
    ASSERT_TRUE(renderer);
    ASSERT_TRUE(renderer->load(input, {}).ok());
    Result<FrameImage> image = renderer->render(0, camera_on_z(5, 0.6));
    ASSERT_TRUE(image.ok()) << image.error().message;
    int mixed = 0;
    for (int y = 30; y < 70; ++y) {
      const float* c = &image->rgba[pixel(*image, 50, y) * 4];
      mixed += c[0] > 0.02f && c[2] > 0.02f;
    }
    EXPECT_EQ(mixed, samples == 1 ? 0 : 40) << samples;
  }
}

// An untextured scene's G-buffer texel is 8 bytes (RG32UI: the material's index and
// the id, the normal), and the shading looks the material up; the 16-byte texel packs
// the material itself. Both must give the same pictures, to the bit, in every AOV:
// three materials of other colours, roughness and metallic, at one sample and four.
TEST(Renderer, CompactGBufferGivesTheWideOnesPicturesToTheBit) {
  RenderInput input = scene_of({make_part(cube_mesh({-1, -1, -0.5}, {0, 1, 0.5}), {-0.5, 0, 0}, "part_000"),
                                make_part(with_sphere_normals(shardkit::test::uv_sphere_mesh({}, 0.6, 24, 48)),
                                          {0.6, 0.2, 0.3}, "part_001")});
  input.scene.materials = {
      Material{.name = "red", .base_color = {0.9, 0.1, 0.05, 1}, .metallic = 0.2, .roughness = 0.7},
      Material{.name = "gold", .base_color = {1, 0.8, 0.3, 1}, .metallic = 1, .roughness = 0.25},
      Material{.name = "matte", .base_color = {0.1, 0.3, 0.8, 1}, .metallic = 0, .roughness = 1}};
  Mesh& sphere = input.scene.parts[1].mesh;
  sphere.triangle_material.resize(sphere.triangles.size());
  for (std::size_t t = 0; t < sphere.triangles.size(); ++t) sphere.triangle_material[t] = 1 + t % 2;
  const auto same_bits = [](const auto& a, const auto& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(a[0])) == 0;
  };
  for (int samples : {1, 4}) {
    std::vector<FrameImage> frames(2);  // wide, compact
    for (bool compact : {false, true}) {
      RenderSettings settings = square(96, samples);
      settings.vectors = true;
      settings.compact_gbuffer = compact;
      auto renderer = make_renderer(settings);
      ASSERT_TRUE(renderer);
      ASSERT_TRUE(renderer->load(input, {}).ok());
      Result<FrameImage> frame = renderer->render(0, camera_on_z(4, 0.8));
      ASSERT_TRUE(frame.ok()) << frame.error().message;
      frames[compact] = std::move(*frame);
    }
    const FrameImage &compact = frames[1], &wide = frames[0];
    EXPECT_GT(count_ids(compact, 2), 500u) << "the sphere is in view";
    EXPECT_TRUE(same_bits(compact.rgba, wide.rgba)) << samples;
    EXPECT_TRUE(same_bits(compact.depth, wide.depth)) << samples;
    EXPECT_TRUE(same_bits(compact.normal, wide.normal)) << samples;
    EXPECT_TRUE(same_bits(compact.position, wide.position)) << samples;
    EXPECT_TRUE(same_bits(compact.motion, wide.motion)) << samples;
    EXPECT_EQ(compact.id, wide.id) << samples;
  }
}

// Reversed float depth: Z stays accurate far from a near plane 10,000 times nearer.
TEST(Renderer, DepthIsAccurateFarBeyondTheNearPlane) {
  auto renderer = make_renderer(square(64, 4));
  ASSERT_TRUE(renderer);
  ASSERT_TRUE(renderer->load(scene_of({make_part(cube_mesh({-50, -50, -1}, {50, 50, 0}), {0, 0, -0.5}, "part_000")}),
                             {}).ok());
  Camera camera = camera_on_z(100, 0.5);
  camera.znear = 0.01;
  camera.zfar = 0;  // infinite
  Result<FrameImage> image = renderer->render(0, camera);
  ASSERT_TRUE(image.ok()) << image.error().message;
  EXPECT_NEAR(image->depth[pixel(*image, 32, 32)], 100.0, 100.0 * 1e-5);
  EXPECT_NEAR(image->depth[pixel(*image, 3, 40)] / 100.0, 1.0, 0.05);
}

// KHR_lights_punctual lights replace the default rig (so nothing lights a floor but
// them: no ambient). A spot lights a disc under it and nothing outside its cone; a
// point light falls off with distance; both together add up.
TEST(Renderer, SceneSpotAndPointLights) {
  Part floor = make_part(cube_mesh({-4, -1.1, -4}, {4, -1, 4}), {0, -1.05, 0}, "part_000");
  floor.closed = true;
  RenderInput input = scene_of({floor});
  SceneLight spot{.kind = SceneLight::Kind::Spot, .name = "", .position = {0, 1, 0}, .direction = {0, -1, 0}, .intensity = 20};
  spot.inner_cone = 0.2;
  spot.outer_cone = 0.3;  // a disc of radius 2 tan(0.3) = 0.62 on the floor
  SceneLight point{.kind = SceneLight::Kind::Point, .name = "", .position = {0, 0, 0}, .intensity = 5};
  Camera camera;
  camera.eye = {0, 6, 0.001};
  camera.target = {0, -1, 0};
  camera.yfov = 1.2;
  auto brightness = [&](const std::vector<SceneLight>& lights, double floor_x) {
    input.lights = lights;
    auto renderer = make_renderer(square(101, 1));
    if (!renderer || !renderer->load(input, {}).ok()) return -1.0f;
    Result<FrameImage> image = renderer->render(0, camera);
    if (!image.ok()) return -1.0f;
    // Floor point (x, -1, 0) seen from straight above: column 50 + x * 50 / (7 tan(0.6)).
    const int column = 50 + int(std::lround(floor_x * 50 / (7 * std::tan(0.6))));
    return image->rgba[pixel(*image, column, 50) * 4];
  };
  EXPECT_GT(brightness({spot}, 0), 0.05f);
  EXPECT_EQ(brightness({spot}, 2), 0.0f);  // outside the cone, no ambient
  const float near = brightness({point}, 0), far = brightness({point}, 2);
  // 1 / d^2 and the angle: (1 / 1) against (1 / 5) * cos = 0.2 / sqrt(5).
  EXPECT_GT(near, far * 5);
  EXPECT_GT(far, 0.0f);
  EXPECT_NEAR(brightness({spot, point}, 2), far, far * 1e-3);
  EXPECT_NEAR(brightness({spot, point}, 0), brightness({spot}, 0) + near, near * 0.01);
}

TEST(Renderer, TrackMovesPartsPerFrame) {
  RenderInput input = two_cubes();
  input.track.frames = 2;
  input.track.pieces.push_back({"part_000", {{-1, 0, 0}, {-1, 2, 0}}, {Quat{}, Quat{}}});
  auto renderer = make_renderer(square(200, 1));
  ASSERT_TRUE(renderer);
  ASSERT_TRUE(renderer->load(input, {}).ok());
  Result<FrameImage> f0 = renderer->render(0, camera_on_z(8, 0.8));
  Result<FrameImage> f1 = renderer->render(1, camera_on_z(8, 0.8));
  ASSERT_TRUE(f0.ok() && f1.ok());
  auto mean_row = [](const FrameImage& im, std::uint32_t id) {
    double sum = 0, n = 0;
    for (int y = 0; y < im.height; ++y)
      for (int x = 0; x < im.width; ++x)
        if (im.id[pixel(im, x, y)] == id) sum += y, n += 1;
    return n > 0 ? sum / n : -1;
  };
  EXPECT_LT(mean_row(*f1, 1), mean_row(*f0, 1) - 20);  // moved up: smaller rows
  EXPECT_NEAR(mean_row(*f1, 2), mean_row(*f0, 2), 1e-9);  // no track: rest pose
  EXPECT_EQ(renderer->render(2, camera_on_z(8, 0.8)).error().kind, ErrorKind::Input);
  EXPECT_EQ(renderer->render(-1, camera_on_z(8, 0.8)).error().kind, ErrorKind::Input);
}

RenderInput one_particle(Vec3 at, double size, Vec3 color) {
  RenderInput input;
  input.track.frames = 1;
  ParticleSnapshot s;
  s.id = {1};
  s.position = {at};
  s.velocity = {{}};
  s.color = {color};
  s.age = {0};
  s.size = {size};
  s.alpha = {1};
  input.track.groups.push_back({"dust", {s}});
  return input;
}

TEST(Renderer, ParticleBillboardBlendsOverTheBackground) {
  RenderSettings settings = square(200, 1);
  settings.background = {0, 0, 1, 1};
  auto renderer = make_renderer(settings);
  ASSERT_TRUE(renderer);
  const double size = 1, d = 5, fov = 0.8;
  ASSERT_TRUE(renderer->load(one_particle({0, 0, 0}, size, {1, 1, 1}), {}).ok());
  Result<FrameImage> image = renderer->render(0, camera_on_z(d, fov));
  ASSERT_TRUE(image.ok()) << image.error().message;
  // The billboard's disc: radius size / 2 at distance d.
  const double r = size / 2 / d / std::tan(fov / 2) * 100;
  std::size_t touched = 0;
  for (std::size_t i = 0; i < image->id.size(); ++i) {
    touched += image->rgba[i * 4] > 1e-4f;
    EXPECT_EQ(image->id[i], 0u);  // particles have no id or Z
    EXPECT_TRUE(std::isinf(image->depth[i]));
  }
  const double disc = std::numbers::pi * r * r;
  EXPECT_NEAR(double(touched), disc, disc * 0.1);
  const std::size_t c = pixel(*image, 100, 100);
  EXPECT_NEAR(image->rgba[c * 4 + 0], 1.0, 0.01);  // white in the middle
  EXPECT_NEAR(image->rgba[c * 4 + 2], 1.0, 0.01);
  EXPECT_EQ(image->rgba[c * 4 + 3], 1.0f);
  const std::size_t corner = 0;  // untouched background stays blue
  EXPECT_EQ(image->rgba[corner * 4 + 0], 0.0f);
  EXPECT_EQ(image->rgba[corner * 4 + 2], 1.0f);
}

// Particles are depth-tested against the frame's depth: at 4x the resolve's, at one
// sample the G-buffer's own (deferred) or the forward pass's.
TEST(Renderer, ParticleBehindAnOpaquePartIsHidden) {
  RenderInput with = one_particle({0, 0, -1}, 1, {1, 0, 0});
  RenderInput wall = scene_of({make_part(cube_mesh({-2, -2, -0.2}, {2, 2, 0}), {0, 0, -0.1}, "part_000")});
  with.scene = wall.scene;
  RenderInput in_front = with;
  in_front.track.groups[0].frames[0].position[0] = {0, 0, 1};
  for (auto [samples, shading] : {std::pair{4, Shading::Automatic}, std::pair{1, Shading::Deferred},
                                  std::pair{1, Shading::Forward}}) {
    RenderSettings settings = square(100, samples);
    settings.shading = shading;
    auto renderer = make_renderer(settings);
    ASSERT_TRUE(renderer);
    ASSERT_TRUE(renderer->load(wall, {}).ok());
    Result<FrameImage> plain = renderer->render(0, camera_on_z(5, 0.8));
    ASSERT_TRUE(renderer->load(with, {}).ok());
    Result<FrameImage> hidden = renderer->render(0, camera_on_z(5, 0.8));
    ASSERT_TRUE(renderer->load(in_front, {}).ok());
    Result<FrameImage> shown = renderer->render(0, camera_on_z(5, 0.8));
    ASSERT_TRUE(plain.ok() && hidden.ok() && shown.ok());
    EXPECT_EQ(plain->rgba, hidden->rgba) << samples << " samples";
    EXPECT_NE(plain->rgba, shown->rgba) << samples << " samples";
    EXPECT_EQ(plain->id, shown->id);  // particles never write id
  }
}

TEST(Renderer, SameInputsGiveTheSameBits) {
  RenderInput input = two_cubes();
  RenderInput particles = one_particle({0, 0, 1}, 0.5, {1, 0.5, 0.2});
  input.track = particles.track;
  auto renderer = make_renderer(square(160, 4));
  ASSERT_TRUE(renderer);
  ASSERT_TRUE(renderer->load(input, {}).ok());
  const Camera camera = auto_camera(input, 1, 0.8);
  Result<FrameImage> a = renderer->render(0, camera);
  Result<FrameImage> b = renderer->render(0, camera);
  ASSERT_TRUE(a.ok() && b.ok());
  auto second = make_renderer(square(160, 4));
  ASSERT_TRUE(second);
  ASSERT_TRUE(second->load(input, {}).ok());
  Result<FrameImage> c = second->render(0, camera);
  ASSERT_TRUE(c.ok());
  for (const FrameImage* other : {&*b, &*c}) {
    ASSERT_EQ(a->rgba.size(), other->rgba.size());
    EXPECT_EQ(std::memcmp(a->rgba.data(), other->rgba.data(), a->rgba.size() * 4), 0);
    EXPECT_EQ(std::memcmp(a->depth.data(), other->depth.data(), a->depth.size() * 4), 0);
    EXPECT_EQ(std::memcmp(a->normal.data(), other->normal.data(), a->normal.size() * 4), 0);
    EXPECT_EQ(a->id, other->id);
  }
}

// An sRGB texel of 128 must shade like the linear base colour it encodes.
TEST(Renderer, BaseColourTextureIsDecodedFromSrgb) {
  RenderInput flat = scene_of({make_part(cube_mesh({-10, -10, -1}, {10, 10, 0}), {0, 0, -0.5}, "part_000")});
  const double linear = std::pow((128 / 255.0 + 0.055) / 1.055, 2.4);
  flat.scene.materials[0].base_color = {linear, linear, linear, 1};
  RenderInput textured = flat;
  textured.scene.materials[0].base_color = {1, 1, 1, 1};
  textured.scene.materials[0].base_color_image = 0;
  textured.scene.images.push_back(Image{"grey", "image/png", {}});
  DecodedImage grey{2, 2, std::vector<std::uint8_t>(16, 128)};
  auto renderer = make_renderer(square(64, 1));
  ASSERT_TRUE(renderer);
  ASSERT_TRUE(renderer->load(flat, {}).ok());
  Result<FrameImage> a = renderer->render(0, camera_on_z(3, 0.8));
  ASSERT_TRUE(renderer->load(textured, {grey}).ok());
  EXPECT_TRUE(renderer->warnings().empty());
  Result<FrameImage> b = renderer->render(0, camera_on_z(3, 0.8));
  ASSERT_TRUE(a.ok() && b.ok());
  const std::size_t c = pixel(*a, 32, 32) * 4;
  EXPECT_GT(a->rgba[c], 0.02f);
  // The G-buffer keeps sqrt(base colour) in 8 bits: one step is 1.7% at this grey.
  // Without the sRGB decode the texture would come out 2.3 times brighter.
  EXPECT_NEAR(b->rgba[c], a->rgba[c], a->rgba[c] * 0.02);
  // A missing texture draws untextured and says so.
  ASSERT_TRUE(renderer->load(textured, {}).ok());
  EXPECT_EQ(renderer->warnings().size(), 1u);
}

// Scenery draws in world space with its own materials and textures (its images
// follow the parts' in the texture list) and the ids after the parts'; it casts
// onto the parts too: a roof above a part darkens the part's top.
TEST(Renderer, SceneryHasItsOwnMaterialsTexturesIdsAndShadows) {
  RenderInput input = scene_of({make_part(cube_mesh({-0.5, -0.5, -0.5}, {0.5, 0.5, 0.5}), {0, 0, 0}, "part_000")});
  input.scene.materials[0].base_color_image = 0;
  input.scene.images.push_back(Image{"red", "image/png", {}});
  Scenery wall;  // behind the cube, facing +z, at z = -2
  wall.name = "wall";
  wall.mesh.positions = {{-6, -6, -2}, {6, -6, -2}, {6, 6, -2}, {-6, 6, -2}};
  wall.mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
  wall.mesh.triangle_material = {1, 1};
  wall.mesh.corner_uvs.assign(6, Vec2{0.5, 0.5});
  wall.materials = {Material{.name = "unused"}, Material{.name = "green", .base_color_image = 0}};
  wall.images.push_back(Image{"green", "image/png", {}});
  input.scene.scenery.push_back(wall);
  const DecodedImage red{1, 1, {255, 0, 0, 255}}, green{1, 1, {0, 255, 0, 255}};
  auto renderer = make_renderer(square(64, 1));
  ASSERT_TRUE(renderer);
  ASSERT_TRUE(renderer->load(input, {red, green}).ok());
  EXPECT_TRUE(renderer->warnings().empty());
  Result<FrameImage> image = renderer->render(0, camera_on_z(4, 0.9));
  ASSERT_TRUE(image.ok()) << image.error().message;
  const std::size_t centre = pixel(*image, 32, 32), corner = pixel(*image, 2, 2);
  EXPECT_EQ(image->id[centre], 1u);
  EXPECT_EQ(image->id[corner], 2u) << "the wall's id follows the part's";
  EXPECT_EQ(count_ids(*image, 0), 0u) << "the wall fills the background";
  EXPECT_GT(image->rgba[centre * 4], 4 * image->rgba[centre * 4 + 1]) << "the part is red";
  EXPECT_GT(image->rgba[corner * 4 + 1], 4 * image->rgba[corner * 4]) << "the wall is green";
  EXPECT_NEAR(image->depth[corner], 6.0, 0.02) << "the wall's camera-space depth";
  EXPECT_NEAR(image->normal[corner * 3 + 2], 1.0, 1e-3);

  // A roof (double-sided, no normals) over the part, seen from the side.
  Scenery roof;
  roof.name = "roof";
  roof.mesh.positions = {{-3, 1.5, -3}, {3, 1.5, -3}, {3, 1.5, 3}, {-3, 1.5, 3}};
  roof.mesh.triangles = {{0, 2, 1}, {0, 3, 2}};
  roof.mesh.triangle_material = {0, 0};
  roof.materials = {Material{.name = "roof", .double_sided = true}};
  Camera side;
  side.eye = {0, 0.8, 4};
  side.target = {0, 0.5, 0};
  RenderInput open = input, covered = input;
  open.scene.scenery.clear();
  covered.scene.scenery = {roof};
  ASSERT_TRUE(renderer->load(open, {red}).ok());
  Result<FrameImage> lit = renderer->render(0, side);
  ASSERT_TRUE(renderer->load(covered, {red}).ok());
  Result<FrameImage> shaded = renderer->render(0, side);
  ASSERT_TRUE(lit.ok() && shaded.ok());
  int darker = 0, top = 0;
  for (std::size_t i = 0; i < lit->id.size(); ++i) {
    if (lit->id[i] != 1 || shaded->id[i] != 1 || lit->normal[i * 3 + 1] < 0.9f) continue;  // the cube's top
    ++top;
    darker += shaded->rgba[i * 4] < lit->rgba[i * 4] * 0.5f;
  }
  EXPECT_GT(top, 20);
  EXPECT_GT(darker, top * 9 / 10) << "the roof shades the part's top";
}

// Floor pixels (id 1) at least 30% darker with `caster` over the floor than with
// it moved far below (still inside the shadow map's bounds).
int pixels_in_its_shadow(const Part& caster) {
  Part floor = make_part(cube_mesh({-3, -1.1, -3}, {3, -1, 3}), {0, -1.05, 0}, "part_000");
  floor.closed = true;
  RenderInput scene = scene_of({floor, caster});
  Camera camera;
  camera.eye = {0, 3, 6};
  camera.target = {0, -1, 0};
  auto renderer = make_renderer(square(128, 1));
  if (!renderer || !renderer->load(scene, {}).ok()) return -1;  // the shadow map is fitted to these bounds
  Result<FrameImage> shadowed = renderer->render(0, camera);
  scene.scene.parts[1].centre_of_mass = {0, -30, 0};
  if (!renderer->load(scene, {}).ok()) return -1;
  Result<FrameImage> lit = renderer->render(0, camera);
  if (!shadowed.ok() || !lit.ok()) return -1;
  int darker = 0;
  for (std::size_t i = 0; i < shadowed->id.size(); ++i)
    if (shadowed->id[i] == 1 && lit->id[i] == 1 && shadowed->rgba[i * 4] < lit->rgba[i * 4] * 0.7f) ++darker;
  return darker;
}

// The default key light casts a shadow. Its pass culls the faces turned from the
// light on closed parts only: an open, single-sided quad whose front faces the floor
// (away from the light) still casts, and so does an open cube.
TEST(Renderer, DefaultKeyLightCastsAShadowFromClosedAndOpenParts) {
  Part cube = make_part(cube_mesh({-0.5, -0.5, -0.5}, {0.5, 0.5, 0.5}), {}, "part_001");
  EXPECT_GT(pixels_in_its_shadow(cube), 200) << "open cube";
  cube.closed = true;
  EXPECT_GT(pixels_in_its_shadow(cube), 200) << "closed cube";
  Mesh quad;
  quad.positions = {{-0.5, 0, -0.5}, {0.5, 0, -0.5}, {0.5, 0, 0.5}, {-0.5, 0, 0.5}};
  quad.triangles = {{0, 1, 2}, {0, 2, 3}};  // normal -y: toward the floor
  EXPECT_GT(pixels_in_its_shadow(make_part(quad, {}, "part_001")), 200) << "open quad";
}

// The beauty of a dense torus (40,000 triangles) above a floor, lit by the default
// key light, its shadow map drawn from casters simplified within `texels` on
// `threads` threads.
Result<FrameImage> torus_over_floor(double texels, unsigned threads = 0) {
  Part floor = make_part(cube_mesh({-3, -1.1, -3}, {3, -1, 3}), {0, -1.05, 0}, "part_000");
  floor.closed = true;
  Part torus = make_part(shardkit::test::torus_mesh(1, 0.35, 200, 100), {0, 0.2, 0}, "part_001");
  torus.closed = true;
  RenderSettings settings = square(256, 1);
  settings.shadow_tolerance_texels = texels;
  settings.threads = threads;
  auto renderer = make_renderer(settings);
  if (!renderer) return internal_error("no renderer");
  if (Status s = renderer->load(scene_of({floor, torus}), {}); !s) return s.error();
  Camera camera;
  camera.eye = {0, 3, 6};
  camera.target = {0, -0.5, 0};
  return renderer->render(0, camera);
}

// Pixels whose colour differs by more than `by` in some channel.
std::size_t pixels_apart(const FrameImage& a, const FrameImage& b, float by) {
  std::size_t apart = 0;
  for (std::size_t i = 0; i < a.id.size(); ++i)
    for (int c = 0; c < 3; ++c)
      if (std::abs(a.rgba[i * 4 + c] - b.rgba[i * 4 + c]) > by) {
        ++apart;
        break;
      }
  return apart;
}

// The default quarter texel leaves the torus's shadow on the floor and on itself as
// it was with every triangle cast: pixels on its edges move a little (measured: 69 of
// 65,536 by more than 2/255 in linear colour, 15 by more than 0.1). 16 texels moves
// the edges by more (568 and 432): the setting reaches the shadow pass.
TEST(Renderer, SimplifiedShadowCastersLeaveTheShadowAsItWas) {
  Result<FrameImage> exact = torus_over_floor(0), simplified = torus_over_floor(0.25),
                     coarse = torus_over_floor(16);
  ASSERT_TRUE(exact.ok() && simplified.ok() && coarse.ok());
  const std::size_t pixels = exact->id.size();
  EXPECT_LE(pixels_apart(*exact, *simplified, 2.0f / 255), pixels / 500);
  EXPECT_LE(pixels_apart(*exact, *simplified, 0.1f), 20u);
  EXPECT_GT(pixels_apart(*exact, *coarse, 0.1f), 200u);
  EXPECT_EQ(exact->id, simplified->id) << "the shadow casters change nothing but the shadow";
}

// The parts are simplified in parallel, each on its own: the same casters, so the
// same bits, for any thread count.
TEST(Renderer, SimplifiedShadowCastersAreTheSameOnAnyThreadCount) {
  Result<FrameImage> one = torus_over_floor(0.25, 1), four = torus_over_floor(0.25, 4);
  ASSERT_TRUE(one.ok() && four.ok());
  ASSERT_EQ(one->rgba.size(), four->rgba.size());
  EXPECT_EQ(std::memcmp(one->rgba.data(), four->rgba.data(), one->rgba.size() * sizeof(float)), 0);
}

TEST(Renderer, RefusesANegativeShadowTolerance) {
  RenderSettings settings = square(16, 1);
  settings.shadow_tolerance_texels = -1;
  Result<std::unique_ptr<Renderer>> refused = Renderer::create(settings);
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.error().message, "the shadow casters' tolerance must be 0..64 shadow-map texels");
}

// render's parser offers the software device 1, 2 and 4 samples and refuses 8 and
// 16 (cli/render/settings.cpp): this is the limit of llvmpipe it relies on.
TEST(Renderer, LlvmpipeMultisamplesAtFourOnly) {
  for (int samples : {2, 4}) {
    auto renderer = make_renderer(square(16, samples));
    ASSERT_TRUE(renderer) << samples;
    EXPECT_EQ(renderer->samples(), 4) << samples;
  }
  for (int samples : {8, 16}) {
    Result<std::unique_ptr<Renderer>> refused = Renderer::create(square(16, samples));
    ASSERT_FALSE(refused) << samples;
    EXPECT_EQ(refused.error().message, std::to_string(samples) + " samples not supported (at most 4)");
  }
}

TEST(Renderer, ErrorsAreResults) {
  RenderSettings bad = square(0, 1);
  EXPECT_EQ(Renderer::create(bad).error().kind, ErrorKind::Input);
  auto renderer = make_renderer(square(16, 1));
  ASSERT_TRUE(renderer);
  EXPECT_FALSE(renderer->render(0, camera_on_z(3, 0.8)).ok());  // before load
  ASSERT_TRUE(renderer->load(unit_sphere_scene(), {}).ok());
  Camera degenerate = camera_on_z(3, 0.8);
  degenerate.target = degenerate.eye;
  EXPECT_EQ(renderer->render(0, degenerate).error().kind, ErrorKind::Input);
  EXPECT_FALSE(renderer->device_description().empty());
  // --device gpu: works where a hardware EGL device exists, else an Internal error.
  RenderSettings gpu = square(16, 1);
  gpu.device = Device::Gpu;
  Result<std::unique_ptr<Renderer>> on_gpu = Renderer::create(gpu);
  if (!on_gpu) {
    EXPECT_EQ(on_gpu.error().kind, ErrorKind::Internal) << on_gpu.error().message;
  }
}

TEST(Renderer, AovsThatAreOffStayEmpty) {
  RenderSettings s = square(32, 1);
  s.depth = s.normal = s.id = false;
  auto renderer = make_renderer(s);
  ASSERT_TRUE(renderer);
  ASSERT_TRUE(renderer->load(unit_sphere_scene(), {}).ok());
  Result<FrameImage> image = renderer->render(0, camera_on_z(4, 0.8));
  ASSERT_TRUE(image.ok());
  EXPECT_EQ(image->rgba.size(), 32u * 32u * 4u);
  EXPECT_TRUE(image->depth.empty() && image->normal.empty() && image->id.empty());
}

}  // namespace
}  // namespace shardkit::render::test

namespace shardkit::render::test {
namespace {

// --jobs runs one Renderer per thread: contexts must not disturb each other.
TEST(Renderer, RenderersOnTwoThreadsAgree) {
  const RenderInput input = two_cubes();
  const Camera camera = auto_camera(input, 1, 0.8);
  Result<FrameImage> results[2] = {internal_error("not run"), internal_error("not run")};
  auto job = [&](int k) {
    Result<std::unique_ptr<Renderer>> r = Renderer::create(square(96, 4));
    if (!r) {
      results[k] = r.error();
      return;
    }
    if (Status s = (*r)->load(input, {}); !s) {
      results[k] = s.error();
      return;
    }
    for (int i = 0; i < 3; ++i) results[k] = (*r)->render(0, camera);
  };
  std::thread a(job, 0), b(job, 1);
  a.join();
  b.join();
  ASSERT_TRUE(results[0].ok()) << results[0].error().message;
  ASSERT_TRUE(results[1].ok()) << results[1].error().message;
  EXPECT_EQ(results[0]->rgba, results[1]->rgba);
  EXPECT_EQ(results[0]->id, results[1]->id);
}

}  // namespace
}  // namespace shardkit::render::test
