// Tests for read_render_input: simulate's animation and particles written with
// write_animated_scene and read back (every key, and keys dropped then resampled),
// frame rate inference without particles, static files, cameras and lights added by
// hand to a written GLB, and the error lines.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "gltf_validator.h"
#include "parts_fixture.h"
#include "shardkit/io/read_render_input.h"
#include "shardkit/io/write_animation.h"
#include "shardkit/io/write_gltf.h"

namespace shardkit::io {
namespace {

using test::test_output_dir;
using namespace test::parts;

// part_000 at rest, part_001 at constant velocity and spin, part_002 falling with a
// spin that speeds up, in `order`; particle groups when `particles`.
Track make_track(int frames, double fps, bool particles) {
  Track t;
  t.fps = fps;
  t.frames = frames;
  const auto [rest, line, fall] = three_pieces(frames, fps);
  t.pieces = {fall, rest, line};  // not part order: the reader keeps track order
  if (!particles) return t;
  ParticleSnapshot a, wide, empty;
  a.id = {7, 9};
  a.position = {{0, 1, 2}, {0.5, 0.25, 1.0 / 3.0}};
  a.velocity = {{0, -1, 0}, {1, 0, 0.1}};
  a.color = {{1, 0.5, 0.25}, {0, 0, 0}};
  a.age = {0, 0.5};
  a.size = {0.01, 0.02};
  a.alpha = {1, 0.5};
  wide = a;
  wide.id = {(std::uint64_t{1} << 40) + 3, 5};
  std::vector<ParticleSnapshot> dust(frames, empty), sparks(frames, empty), none(frames, empty);
  dust[0] = a;
  dust[2] = a;
  dust[2].id = {9, 10};
  sparks[frames - 1] = wide;
  t.groups = {{"dust", dust}, {"sparks", sparks}, {"nothing", none}};
  return t;
}

std::string write(const std::string& dir, const std::string& name, const Track& t, double tolerance) {
  AnimationOptions options;
  options.key_tolerance = tolerance;
  const std::string path = dir + "/" + name;
  const Status s = write_animated_scene(make_scene(), t, options, path);
  EXPECT_TRUE(s.ok()) << s.error().message;
  return path;
}

RenderInput read(const std::string& path) {
  Result<RenderInput> r = read_render_input(path);
  EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().message);
  return r.ok() ? *r : RenderInput{};
}

// The float a double was written as. Through a volatile: GCC 12.2's SLP vectoriser
// (-O2 and up) drops the double -> float -> double round trip of the first two
// members of `{f(v.x), f(v.y), f(v.z)}`, which made these comparisons fail.
double f(double v) {
  volatile float rounded = static_cast<float>(v);
  return rounded;
}
Vec3 f(Vec3 v) { return {f(v.x), f(v.y), f(v.z)}; }

double rotation_angle(const Quat& a, const Quat& b) {
  const double d = std::abs(a.x * b.x + a.y * b.y + a.z * b.z + a.w * b.w);
  return 2 * std::acos(std::min(1.0, d));
}

// Every frame exactly the written float (all keys kept).
void expect_exact(const Track& back, const Track& t) {
  ASSERT_EQ(back.pieces.size(), t.pieces.size());
  for (std::size_t p = 0; p < t.pieces.size(); ++p) {
    const PieceTrack &b = back.pieces[p], &w = t.pieces[p];
    EXPECT_EQ(b.node, w.node);
    ASSERT_EQ(b.translation.size(), std::size_t(t.frames));
    ASSERT_EQ(b.rotation.size(), std::size_t(t.frames));
    for (int i = 0; i < t.frames; ++i) {
      EXPECT_EQ(b.translation[i], f(w.translation[i])) << w.node << " frame " << i;
      const Quat q = w.rotation[i];
      EXPECT_EQ(b.rotation[i], (Quat{f(q.x), f(q.y), f(q.z), f(q.w)})) << w.node << " frame " << i;
    }
  }
}

TEST(ReadRenderInput, EveryKeyComesBackAsWritten) {
  const std::string dir = test_output_dir("render_input_every_key");
  const Track t = make_track(11, 10, true);
  for (const char* name : {"all.glb", "all.gltf"}) {
    const RenderInput in = read(write(dir, name, t, 0));
    EXPECT_EQ(in.track.fps, 10);
    EXPECT_EQ(in.track.frames, 11);
    expect_exact(in.track, t);
    EXPECT_EQ(in.scene.parts.size(), 3u);
    EXPECT_EQ(in.scene.root_name, "bunny");
    EXPECT_TRUE(in.cameras.empty());
    EXPECT_TRUE(in.lights.empty());
  }
}

TEST(ReadRenderInput, ParticlesComeBackPerFrame) {
  const Track t = make_track(5, 24, true);
  const RenderInput in = read(write(test_output_dir("render_input_particles"), "p.glb", t, 0));
  ASSERT_EQ(in.track.groups.size(), 3u);
  for (std::size_t g = 0; g < 3; ++g) {
    const ParticleTrack &b = in.track.groups[g], &w = t.groups[g];
    EXPECT_EQ(b.group, w.group);
    ASSERT_EQ(b.frames.size(), 5u);
    for (std::size_t i = 0; i < 5; ++i) {
      const ParticleSnapshot &bs = b.frames[i], &ws = w.frames[i];
      EXPECT_EQ(bs.id, ws.id) << w.group << " frame " << i;
      ASSERT_EQ(bs.position.size(), ws.position.size());
      for (std::size_t k = 0; k < ws.id.size(); ++k) {
        EXPECT_EQ(bs.position[k], f(ws.position[k]));
        EXPECT_EQ(bs.velocity[k], f(ws.velocity[k]));
        EXPECT_EQ(bs.color[k], f(ws.color[k]));
        EXPECT_EQ(bs.size[k], f(ws.size[k]));
        EXPECT_EQ(bs.alpha[k], f(ws.alpha[k]));
        EXPECT_EQ(bs.age[k], f(ws.age[k]));
      }
    }
  }
  EXPECT_EQ(in.track.groups[1].frames[4].id[0], (std::uint64_t{1} << 40) + 3);  // VEC2 id
  EXPECT_EQ(in.track.fps, 24);
}

// Dropped keys are resampled with LINEAR: within the writer's tolerance of the
// simulation, and exactly the interpolation of the kept float keys.
TEST(ReadRenderInput, DroppedKeysAreResampledAtEveryFrame) {
  const double tolerance = 1e-3;
  const Track t = make_track(31, 30, true);
  const std::string path = write(test_output_dir("render_input_dropped"), "d.glb", t, tolerance);
  const Glb raw = parse_glb(read_file(path));
  std::size_t keys = 0;  // over the 6 channels; every frame would be 6 * 31
  for (const auto& sampler : raw.json["animations"][0]["samplers"]) {
    keys += raw.json["accessors"][sampler["input"].get<int>()]["count"].get<std::size_t>();
  }
  EXPECT_LT(keys, 6u * 31u / 2u);  // keys were dropped (rest and line: 2 each)
  const RenderInput in = read(path);
  ASSERT_EQ(in.track.frames, 31);
  ASSERT_EQ(in.track.pieces.size(), 3u);
  for (std::size_t p = 0; p < 3; ++p) {
    const PieceTrack &b = in.track.pieces[p], &w = t.pieces[p];
    ASSERT_EQ(b.translation.size(), 31u);
    ASSERT_EQ(b.rotation.size(), 31u);
    for (int i = 0; i < 31; ++i) {
      EXPECT_LE(length(b.translation[i] - w.translation[i]), tolerance + 1e-6) << w.node << " " << i;
      EXPECT_LE(rotation_angle(b.rotation[i], w.rotation[i]), tolerance + 1e-6) << w.node << " " << i;
    }
  }
  // part_001 moves on a line: two keys, frame 12 is 12/30 of the way between them.
  const PieceTrack& line = in.track.pieces[2];
  const Vec3 first = f(t.pieces[2].translation[0]), last = f(t.pieces[2].translation[30]);
  const Vec3 expected = first + (last - first) * (12.0 / 30.0);
  EXPECT_NEAR(line.translation[12].x, expected.x, 1e-12);
  EXPECT_NEAR(line.translation[12].y, expected.y, 1e-12);
  EXPECT_NEAR(line.translation[12].z, expected.z, 1e-12);
  EXPECT_NEAR(rotation_angle(line.rotation[12], about_z(0.3 * 12 / 30.0)), 0, 1e-6);
}

TEST(ReadRenderInput, RateIsInferredWithoutParticles) {
  const std::string dir = test_output_dir("render_input_rate");
  for (double fps : {10.0, 24.0, 30.0, 60.0}) {
    const Track t = make_track(7, fps, false);
    std::string name = std::to_string(int(fps));
    name += "fps.glb";
    const RenderInput in = read(write(dir, name, t, 0));
    EXPECT_EQ(in.track.fps, fps);
    EXPECT_EQ(in.track.frames, 7);
    expect_exact(in.track, t);
    EXPECT_TRUE(in.track.groups.empty());
  }
  // Dropped keys: the falling piece keeps frame 1, so the rate is still found.
  const Track t = make_track(20, 30, false);
  const RenderInput in = read(write(dir, "dropped.glb", t, 1e-3));
  EXPECT_EQ(in.track.fps, 30);
  EXPECT_EQ(in.track.frames, 20);
}

TEST(ReadRenderInput, StaticFileHasNoFrames) {
  const std::string path = test_output_dir("render_input_static") + "/parts.glb";
  ASSERT_TRUE(write_parts_scene(make_scene(), path).ok());
  const RenderInput in = read(path);
  EXPECT_EQ(in.track.frames, 0);
  EXPECT_TRUE(in.track.pieces.empty());
  EXPECT_EQ(in.scene.parts.size(), 3u);
  // And an animated file with no frames.
  const RenderInput none = read(write(test_output_dir("render_input_no_frames"), "n.glb",
                                      make_track(0, 30, false), 0));
  EXPECT_EQ(none.track.frames, 0);
}

// ---------------------------------------------------------------------------------------
// Cameras and lights, added to a written file.

std::vector<std::uint8_t> pack_glb(const nlohmann::json& json, const std::vector<std::uint8_t>& bin) {
  std::string text = json.dump();
  while (text.size() % 4) text.push_back(' ');
  std::vector<std::uint8_t> out;
  const auto put = [&](std::uint32_t v) {
    for (int i = 0; i < 4; ++i) out.push_back(std::uint8_t(v >> (8 * i)));
  };
  put(0x46546C67);
  put(2);
  put(std::uint32_t(12 + 8 + text.size() + 8 + bin.size()));
  put(std::uint32_t(text.size()));
  put(0x4E4F534A);
  out.insert(out.end(), text.begin(), text.end());
  put(std::uint32_t(bin.size()));
  put(0x004E4942);
  out.insert(out.end(), bin.begin(), bin.end());
  return out;
}

constexpr double kHalf = 0.7071067811865476;

// A camera root (turned 90 degrees about +y: looks down world -x) and a scaled rig
// root with a spot light child turned -90 degrees about x (points down).
Glb with_rigs(Glb g) {
  auto& nodes = g.json["nodes"];
  const int cam = int(nodes.size()), rig = cam + 1, spot = cam + 2, point = cam + 3;
  nodes.push_back({{"name", "cam"}, {"camera", 0}, {"translation", {1, 2, 3}}, {"rotation", {0, kHalf, 0, kHalf}}});
  nodes.push_back({{"name", "rig"}, {"translation", {0, 10, 0}}, {"scale", {2, 2, 2}}, {"children", {spot, point}}});
  nodes.push_back({{"name", "spot"},
                   {"translation", {1, 0, 0}},
                   {"rotation", {-kHalf, 0, 0, kHalf}},
                   {"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}});
  nodes.push_back({{"name", ""}, {"extensions", {{"KHR_lights_punctual", {{"light", 1}}}}}});
  g.json["scenes"][0]["nodes"] = {0, cam, rig};
  g.json["cameras"] = {{{"type", "perspective"}, {"perspective", {{"yfov", 0.5}, {"znear", 0.1}, {"zfar", 100}}}}};
  g.json["extensionsUsed"].push_back("KHR_lights_punctual");
  g.json["extensions"]["KHR_lights_punctual"] = {
      {"lights",
       {{{"type", "spot"}, {"color", {1, 0.5, 0.25}}, {"intensity", 3}, {"range", 50},
         {"spot", {{"innerConeAngle", 0.1}, {"outerConeAngle", 0.5}}}},
        {{"type", "point"}, {"name", "bulb"}}}}};
  return g;
}

TEST(ReadRenderInput, CamerasAndLightsWithWorldTransforms) {
  const std::string dir = test_output_dir("render_input_rigs");
  const Glb g = with_rigs(parse_glb(read_file(write(dir, "a.glb", make_track(4, 10, true), 0))));
  const std::string path = dir + "/rigs.glb";
  const auto bytes = pack_glb(g.json, g.bin);
  write_file(path, std::string(bytes.begin(), bytes.end()));
  EXPECT_TRUE(test::PassesGltfValidator(path));
  const RenderInput in = read(path);
  EXPECT_EQ(in.track.frames, 4);
  EXPECT_EQ(in.scene.parts.size(), 3u);
  ASSERT_EQ(in.cameras.size(), 1u);
  const SceneCamera& c = in.cameras[0];
  EXPECT_EQ(c.name, "cam");
  EXPECT_EQ(c.position, (Vec3{1, 2, 3}));
  EXPECT_NEAR(c.rotation.y, kHalf, 1e-12);
  EXPECT_NEAR(c.rotation.w, kHalf, 1e-12);
  EXPECT_NEAR(c.rotation.x, 0, 1e-12);
  EXPECT_EQ(c.yfov, 0.5);
  EXPECT_EQ(c.znear, 0.1);
  EXPECT_EQ(c.zfar, 100);
  ASSERT_EQ(in.lights.size(), 2u);
  const SceneLight& s = in.lights[0];
  EXPECT_EQ(s.kind, SceneLight::Kind::Spot);
  EXPECT_EQ(s.name, "spot");
  EXPECT_EQ(s.position, (Vec3{2, 10, 0}));
  EXPECT_NEAR(s.direction.x, 0, 1e-12);
  EXPECT_NEAR(s.direction.y, -1, 1e-12);
  EXPECT_NEAR(s.direction.z, 0, 1e-12);
  EXPECT_EQ(s.color, (Vec3{1, 0.5, 0.25}));
  EXPECT_EQ(s.intensity, 3);
  EXPECT_EQ(s.range, 50);
  EXPECT_EQ(s.inner_cone, 0.1);
  EXPECT_EQ(s.outer_cone, 0.5);
  const SceneLight& p = in.lights[1];
  EXPECT_EQ(p.kind, SceneLight::Kind::Point);
  EXPECT_EQ(p.name, "bulb");  // the light's name when the node has none
  EXPECT_EQ(p.position, (Vec3{0, 10, 0}));
  EXPECT_EQ(p.direction, (Vec3{0, 0, -1}));
}

// ---------------------------------------------------------------------------------------
// Errors.

std::string error_of(const std::string& path, const nlohmann::json& json, const std::vector<std::uint8_t>& bin) {
  const auto bytes = pack_glb(json, bin);
  write_file(path, std::string(bytes.begin(), bytes.end()));
  Result<RenderInput> r = read_render_input(path);
  if (r.ok()) return "no error";
  EXPECT_EQ(r.error().kind, ErrorKind::Input);
  EXPECT_EQ(r.error().message.find('\n'), std::string::npos);
  EXPECT_EQ(r.error().message.rfind(path + ": ", 0), 0u) << r.error().message;
  return r.error().message.substr(path.size() + 2);
}

TEST(ReadRenderInput, ErrorsNameTheFileAndTheProblem) {
  const std::string dir = test_output_dir("render_input_errors");
  const Glb g = parse_glb(read_file(write(dir, "a.glb", make_track(4, 10, true), 0)));
  Glb step = g;
  step.json["animations"][0]["samplers"][1]["interpolation"] = "STEP";
  EXPECT_EQ(error_of(dir + "/step.glb", step.json, step.bin),
            "animation 'simulate' channel 1: interpolation STEP is not LINEAR");
  Glb scale = g;
  scale.json["animations"][0]["channels"][0]["target"]["path"] = "scale";
  EXPECT_NE(error_of(dir + "/scale.glb", scale.json, scale.bin).find("animates 'scale'"), std::string::npos);
  Glb two_roots = g;
  two_roots.json["nodes"].push_back({{"name", "extra"}, {"mesh", 0}});
  two_roots.json["scenes"][0]["nodes"] = {0, int(two_roots.json["nodes"].size()) - 1};
  EXPECT_EQ(error_of(dir + "/roots.glb", two_roots.json, two_roots.bin),
            "not a Shardkit parts file: the scene has 2 root nodes that are not camera or light rigs, not 1");
  Glb frames = g;
  frames.json["extensions"]["SHARDKIT_particles"]["groups"][1]["frame_counts"] = {0, 0, 0};
  EXPECT_NE(error_of(dir + "/frames.glb", frames.json, frames.bin).find("has 3 frames, not 4"), std::string::npos);
  Glb off_grid = g;
  off_grid.json["extensions"]["SHARDKIT_particles"]["fps"] = 7;
  EXPECT_NE(error_of(dir + "/grid.glb", off_grid.json, off_grid.bin).find("is not on a frame at"), std::string::npos);
  Glb ortho = with_rigs(g);
  ortho.json["cameras"][0] = {{"type", "orthographic"}, {"orthographic", {{"xmag", 1}, {"ymag", 1}, {"znear", 0.1}, {"zfar", 10}}}};
  EXPECT_NE(error_of(dir + "/ortho.glb", ortho.json, ortho.bin).find("'orthographic' is not supported"), std::string::npos);
  Glb not_ours = g;
  not_ours.json["nodes"][1].erase("extras");
  EXPECT_EQ(error_of(dir + "/plain.glb", not_ours.json, not_ours.bin),
            "not a Shardkit parts file: node 'part_000' has no extras");
  Result<RenderInput> missing = read_render_input(dir + "/absent.glb");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().message.rfind(dir + "/absent.glb: ", 0), 0u);
}


// Values as the renderer needs them (docs/robustness.md, "Readers"): each bad one is
// an input error naming the file and the element, not something render trips on.
TEST(ReadRenderInput, BadTransformsAndValuesAreInputErrors) {
  const std::string dir = test_output_dir("render_input_bad_values");
  const Glb g = with_rigs(parse_glb(read_file(write(dir, "a.glb", make_track(4, 10, true), 0))));
  const int cam = int(g.json["scenes"][0]["nodes"][1]), rig = cam + 1, spot = cam + 2;
  Glb huge = g;
  huge.json["nodes"][cam]["translation"] = {1, 1e300, 3};
  EXPECT_EQ(error_of(dir + "/huge.glb", huge.json, huge.bin),
            "node " + std::to_string(cam) + " (cam): translation has a non-finite or huge entry");
  Glb flat = g;
  flat.json["nodes"][rig]["scale"] = {2, 0, 2};
  EXPECT_EQ(error_of(dir + "/flat.glb", flat.json, flat.bin),
            "node " + std::to_string(spot) + " (spot): world transform is degenerate (determinant 0) or has a huge entry");
  Glb overflow = g;
  overflow.json["nodes"][rig]["scale"] = {1e10, 1e10, 1e10};
  overflow.json["nodes"][spot]["scale"] = {1e10, 1e10, 1e10};
  EXPECT_EQ(error_of(dir + "/overflow.glb", overflow.json, overflow.bin),
            "node " + std::to_string(spot) + " (spot): world transform is degenerate (determinant 0) or has a huge entry");
  Glb fov = g;
  fov.json["cameras"][0]["perspective"]["yfov"] = 1e300;
  EXPECT_EQ(error_of(dir + "/fov.glb", fov.json, fov.bin),
            "camera 0: yfov, znear or zfar is NaN, infinite or beyond the float range");
}

// A NaN in the binary chunk of an animation or of the particles.
TEST(ReadRenderInput, NonFiniteAnimationAndParticleValuesAreInputErrors) {
  const std::string dir = test_output_dir("render_input_bad_floats");
  const Glb g = parse_glb(read_file(write(dir, "a.glb", make_track(4, 10, true), 0)));
  auto patched = [&](int accessor, std::size_t element) {
    Glb out = g;
    const nlohmann::json& a = out.json["accessors"][accessor];
    const nlohmann::json& view = out.json["bufferViews"][a["bufferView"].get<int>()];
    const int components = a["type"] == "VEC3" ? 3 : (a["type"] == "VEC4" ? 4 : 1);
    const std::size_t at = view.value("byteOffset", std::size_t(0)) + a.value("byteOffset", std::size_t(0)) +
                           4 * components * element;
    const float nan = std::nanf("");
    std::memcpy(out.bin.data() + at, &nan, 4);
    return out;
  };
  const nlohmann::json& channel = g.json["animations"][0]["channels"][0];
  const int sampler = channel["sampler"];
  const int output = g.json["animations"][0]["samplers"][sampler]["output"];
  const std::string path = channel["target"]["path"];
  const Glb key = patched(output, 1);
  EXPECT_EQ(error_of(dir + "/key.glb", key.json, key.bin),
            "animation 'simulate' channel 0: " + path + " 1 " +
                (path == "translation" ? "is NaN, infinite or beyond 1e18" : "is NaN, infinite or beyond the float range"));
  const int position = g.json["extensions"]["SHARDKIT_particles"]["groups"][0]["attributes"]["position"];
  const Glb particle = patched(position, 1);
  EXPECT_EQ(error_of(dir + "/particle.glb", particle.json, particle.bin),
            "SHARDKIT_particles group 'dust' attributes.position 1 is NaN, infinite or beyond 1e18");
}

}  // namespace
}  // namespace shardkit::io
