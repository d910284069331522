// render with scenery, end to end: a parts file with a floor quad 40 times the part's
// size (what simulate writes for an infinite collider plane) goes through the parts
// writer, render reads it and draws the floor into every AOV, with the part's shadow
// on it, sharp, and the automatic camera frames the part, not the floor.
#include <array>
#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_runner.h"
#include "gltf_validator.h"
#include "shardkit/io/exr.h"
#include "shardkit/io/write_gltf.h"

namespace shardkit::test {
namespace {

using json = nlohmann::ordered_json;

constexpr std::uint32_t kPartId = 1, kFloorId = 2;  // node 1 is the part, node 2 the floor

// A unit cube (half size 0.5) centred at `centre`, outward counter-clockwise faces.
Part cube_part(Vec3 centre) {
  Part part;
  part.name = "part_000";
  part.centre_of_mass = centre;
  part.closed = true;
  Mesh& m = part.mesh;
  for (int i = 0; i < 8; ++i) m.positions.push_back({i & 1 ? 0.5 : -0.5, i & 2 ? 0.5 : -0.5, i & 4 ? 0.5 : -0.5});
  const std::array<std::array<std::uint32_t, 4>, 6> faces{
      {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}}};
  for (const auto& f : faces) {
    m.triangles.push_back({f[0], f[1], f[2]});
    m.triangles.push_back({f[0], f[2], f[3]});
  }
  m.triangle_material.assign(m.triangles.size(), 0);
  part.volume = part.mass = 1;
  part.area = 6;
  part.bbox_min = centre - Vec3{0.5, 0.5, 0.5};
  part.bbox_max = centre + Vec3{0.5, 0.5, 0.5};
  return part;
}

// A cube whose bottom is 1.5 above a 40 x 40 floor quad at y = 0, without normals.
PartsScene cube_over_floor() {
  PartsScene s;
  s.root_name = "cube";
  s.materials = {Material{"surface", {0.8, 0.3, 0.2, 1}, 0.0, 0.8, -1, false}};
  s.interior_material = -1;
  s.parts.push_back(cube_part({0, 2, 0}));
  Scenery floor;
  floor.name = "floor";
  floor.mesh.positions = {{-20, 0, -20}, {20, 0, -20}, {20, 0, 20}, {-20, 0, 20}};
  floor.mesh.triangles = {{0, 2, 1}, {0, 3, 2}};  // facing +y
  floor.mesh.triangle_material = {0, 0};
  floor.materials = {Material{"ground", {0.6, 0.6, 0.6, 1}, 0.0, 1.0, -1, false}};
  s.scenery.push_back(floor);
  return s;
}

// The scene as .gltf with a directional light (KHR_lights_punctual) on a rig root
// that travels along `direction`: the node's local -z turned onto it.
std::string write_with_light(const std::string& dir, Vec3 direction) {
  const std::string plain = dir + "/scene.gltf";
  const Status written = io::write_parts_scene(cube_over_floor(), plain);
  EXPECT_TRUE(written.ok()) << written.error().message;
  EXPECT_TRUE(PassesGltfValidator(plain));
  json doc = json::parse(read_text(plain));
  const Vec3 from{0, 0, -1}, to = normalized(direction);
  const Vec3 axis = cross(from, to);
  const double w = 1 + dot(from, to), n = std::sqrt(dot(axis, axis) + w * w);
  doc["extensionsUsed"] = json::array({"KHR_lights_punctual"});
  doc["extensions"]["KHR_lights_punctual"]["lights"] =
      json::array({{{"type", "directional"}, {"color", {1, 1, 1}}, {"intensity", 3}}});
  doc["nodes"].push_back({{"name", "sun"},
                          {"rotation", {axis.x / n, axis.y / n, axis.z / n, w / n}},
                          {"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}});
  doc["scenes"][0]["nodes"].push_back(doc["nodes"].size() - 1);
  const std::string lit = dir + "/lit.gltf";
  write_text(lit, doc.dump(2));
  return lit;
}

struct Frame {
  FrameImage image;
  // The pixel a world point lands on, through the EXR's worldToNDC (row-major).
  std::size_t at(Vec3 p) const {
    const auto& m = image.world_to_ndc;
    const double x = m[0] * p.x + m[1] * p.y + m[2] * p.z + m[3];
    const double y = m[4] * p.x + m[5] * p.y + m[6] * p.z + m[7];
    const double w = m[12] * p.x + m[13] * p.y + m[14] * p.z + m[15];
    const int px = int(std::floor((x / w * 0.5 + 0.5) * image.width));
    const int py = int(std::floor((0.5 - y / w * 0.5) * image.height));  // row 0 at the top
    EXPECT_TRUE(px >= 0 && px < image.width && py >= 0 && py < image.height) << p.x << "," << p.y << "," << p.z;
    return std::size_t(std::clamp(py, 0, image.height - 1)) * image.width + std::clamp(px, 0, image.width - 1);
  }
  float red(Vec3 p) const { return image.rgba[4 * at(p)]; }
  std::uint32_t id(Vec3 p) const { return image.id[at(p)]; }
};

Frame render_exr(const std::vector<std::string>& args, const std::string& exr) {
  CliRun run = run_render(args);
  EXPECT_EQ(run.exit_code, 0) << run.err;
  Result<FrameImage> image = io::read_exr(exr);
  EXPECT_TRUE(image.ok()) << (image.ok() ? "" : image.error().message);
  return {image.ok() ? *image : FrameImage{}};
}

// Light along (1, -1, 0): the cube (x, z in [-0.5, 0.5], y in [1.5, 2.5]) shades the
// floor where x is in [1, 3] and z in [-0.5, 0.5]; the camera looks straight down.
TEST(RenderScenery, FloorReceivesTheSharpShadowOfThePartAndCarriesItsId) {
  const std::string dir = test_output_dir("RenderScenery.FloorReceivesTheSharpShadowOfThePartAndCarriesItsId");
  const std::string scene = write_with_light(dir, {1, -1, 0});
  const std::string exr = dir + "/top.exr";
  const Frame f = render_exr({scene, "-o", exr, "--eye", "0,8,0", "--target", "0,0,0", "--size", "512x512", "-q"}, exr);
  ASSERT_EQ(f.image.width, 512);

  const Vec3 shadowed{2, 0, 0}, lit_left{-2, 0, 0}, lit_front{0, 0, 2}, lit_beyond{2, 0, 1.5};
  for (Vec3 p : {shadowed, lit_left, lit_front, lit_beyond}) EXPECT_EQ(f.id(p), kFloorId) << p.x << "," << p.z;
  EXPECT_EQ(f.id({0, 2.5, 0}), kPartId);
  const float lit = f.red(lit_left);
  EXPECT_GT(lit, 0.1f) << "the floor is drawn lit";
  EXPECT_NEAR(f.red(lit_front), lit, lit * 0.05f);
  EXPECT_NEAR(f.red(lit_beyond), lit, lit * 0.05f);
  EXPECT_LT(f.red(shadowed), lit * 0.1f) << "the part's shadow on the floor";
  // Sharp: across the shadow's far edge at x = 3, at most 3 pixels (0.04 here, 1/1000
  // of the floor) lie between dark and lit. A map fitted to the floor's bounds (57
  // units over 1024 texels, filtered over 3) blurs it over about 10.
  std::set<std::size_t> penumbra;
  for (double x = 2.7; x < 3.3; x += 0.002) {
    const std::size_t i = f.at({x, 0, 0});
    const float r = f.image.rgba[4 * i];
    if (r > lit * 0.1f && r < lit * 0.9f) penumbra.insert(i);
  }
  EXPECT_LE(penumbra.size(), 3u);
  EXPECT_LT(f.red({2.9, 0, 0}), lit * 0.1f);
  EXPECT_GT(f.red({3.1, 0, 0}), lit * 0.9f);
  // Depth and normals of the floor: straight down, 8 away along the viewing axis.
  const std::size_t i = f.at(lit_front);
  EXPECT_NEAR(f.image.depth[i], 8.0, 0.02) << "planar Z: the whole floor is 8 away";
  EXPECT_NEAR(f.image.normal[3 * i + 1], 1.0, 1e-3);
}

// Without a camera in the file the automatic camera frames the part: the floor fills
// the rest of the picture but does not push the camera back.
TEST(RenderScenery, AutomaticCameraFramesThePartsNotTheFloor) {
  const std::string dir = test_output_dir("RenderScenery.AutomaticCameraFramesThePartsNotTheFloor");
  const std::string scene = dir + "/scene.glb";
  const Status written = io::write_parts_scene(cube_over_floor(), scene);
  ASSERT_TRUE(written.ok()) << written.error().message;
  ASSERT_TRUE(PassesGltfValidator(scene));
  const std::string exr = dir + "/auto.exr";
  const Frame f = render_exr({scene, "-o", exr, "--size", "160x90", "--png", "-q"}, exr);
  ASSERT_EQ(f.image.width, 160);
  std::size_t part = 0, floor = 0, background = 0;
  for (std::uint32_t id : f.image.id) {
    part += id == kPartId;
    floor += id == kFloorId;
    background += id == 0;
  }
  const std::size_t pixels = f.image.id.size();
  EXPECT_GT(part, pixels / 8) << "the cube fills its share of the picture";
  EXPECT_GT(floor, pixels / 4) << "the floor is drawn around it";
  // The floor's far edge is 20 away: it is drawn to there (no far-plane cut), and the
  // sky above it stays background.
  EXPECT_GT(background, 0u);
  for (std::size_t i = 0; i < pixels; ++i)
    if (f.image.id[i] == kFloorId) {
      EXPECT_TRUE(std::isfinite(f.image.depth[i]));
    }
  EXPECT_EQ(f.id({0, 2, 0}), kPartId);
}

}  // namespace
}  // namespace shardkit::test
