// Tests for write_animated_scene: the "simulate" animation (channels, key times,
// quaternion signs, key dropping) and the SHARDKIT_particles extension, read back from
// the raw GLB, and every file through the Khronos validator.
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "gltf_validator.h"
#include "parts_fixture.h"
#include "shardkit/io/write_animation.h"
#include "shardkit/io/write_gltf.h"

namespace shardkit::io {
namespace {

using test::PassesGltfValidator;
using test::test_output_dir;
using namespace test::parts;

constexpr double kPi = 3.14159265358979323846;

// part_000 at rest, part_001 moving at constant velocity and spinning at a constant
// rate, part_002 falling (a parabola) with a spin that speeds up.
Track make_track(int frames = 11, double fps = 10) {
  Track t;
  t.fps = fps;
  t.frames = frames;
  const auto [rest, line, fall] = three_pieces(frames, fps);
  t.pieces = {rest, line, fall};
  ParticleSnapshot a, b, empty;
  a.id = {7, 9};
  a.position = {{0, 1, 2}, {0.5, 0.25, 0}};
  a.velocity = {{0, -1, 0}, {1, 0, 0}};
  a.color = {{1, 0.5, 0.25}, {0, 0, 0}};
  a.age = {0, 0.5};
  a.size = {0.01, 0.02};
  a.alpha = {1, 0.5};
  b = a;
  b.id = {9, 10};
  std::vector<ParticleSnapshot> dust(frames, empty), sparks(frames, empty), none(frames, empty);
  ParticleSnapshot wide = a;
  wide.id = {(std::uint64_t{1} << 40) + 3, 5};
  if (frames > 0) {
    dust[0] = a;
    sparks[frames - 1] = wide;
  }
  if (frames > 2) dust[2] = b;
  t.groups = {{"dust", dust}, {"sparks", sparks}, {"nothing", none}};
  return t;
}

std::vector<std::uint8_t> encode(const PartsScene& s, const Track& t, double tolerance = 0,
                                 GltfContainer c = GltfContainer::Glb) {
  AnimationOptions options;
  options.key_tolerance = tolerance;
  auto bytes = encode_animated_scene(s, t, options, c);
  EXPECT_TRUE(bytes.ok()) << bytes.error().message;
  return bytes.ok() ? *bytes : std::vector<std::uint8_t>{};
}

std::string write_to(const std::string& dir, const std::string& name, const PartsScene& s,
                     const Track& t, double tolerance) {
  const std::string path = dir + "/" + name;
  AnimationOptions options;
  options.key_tolerance = tolerance;
  const Status status = write_animated_scene(s, t, options, path);
  EXPECT_TRUE(status.ok()) << status.error().message;
  return path;
}

const nlohmann::json& animation(const Glb& g) { return g.json["animations"][0]; }

// The sampler of the channel targeting (node, path).
const nlohmann::json& sampler_of(const Glb& g, int node, const std::string& path) {
  for (const auto& c : animation(g)["channels"]) {
    if (c["target"]["node"] == node && c["target"]["path"] == path) {
      return animation(g)["samplers"][c["sampler"].get<int>()];
    }
  }
  static const nlohmann::json none;
  ADD_FAILURE() << "no channel for node " << node << " " << path;
  return none;
}

std::vector<float> key_times(const Glb& g, int node, const std::string& path) {
  return g.values<float>(sampler_of(g, node, path)["input"]);
}

std::vector<float> key_values(const Glb& g, int node, const std::string& path) {
  return g.values<float>(sampler_of(g, node, path)["output"]);
}

// ---------------------------------------------------------------------------------------

TEST(WriteAnimation, GlbAndGltfPassTheValidator) {
  const std::string dir = test_output_dir("WriteAnimation.GlbAndGltfPassTheValidator");
  const PartsScene s = make_scene();
  const Track t = make_track();
  EXPECT_TRUE(PassesGltfValidator(write_to(dir, "all_keys.glb", s, t, 0)));
  EXPECT_TRUE(PassesGltfValidator(write_to(dir, "all_keys.gltf", s, t, 0)));
  EXPECT_TRUE(PassesGltfValidator(write_to(dir, "reduced.glb", s, t, 1e-4)));
  EXPECT_TRUE(PassesGltfValidator(write_to(dir, "one_frame.glb", s, make_track(1), 1e-4)));
  EXPECT_TRUE(PassesGltfValidator(write_to(dir, "no_frames.glb", s, make_track(0), 0)));
}

TEST(WriteAnimation, ChannelsTargetPartNodesWithLinearSamplers) {
  const Glb g = parse_glb(encode(make_scene(), make_track()));
  ASSERT_EQ(g.json["animations"].size(), 1u);
  EXPECT_EQ(animation(g)["name"], "simulate");
  const auto& channels = animation(g)["channels"];
  ASSERT_EQ(channels.size(), 6u);
  const char* paths[] = {"translation", "rotation"};
  for (int c = 0; c < 6; ++c) {
    EXPECT_EQ(channels[c]["sampler"], c);
    EXPECT_EQ(channels[c]["target"]["node"], 1 + c / 2);  // track order = part order here
    EXPECT_EQ(channels[c]["target"]["path"], paths[c % 2]);
    EXPECT_EQ(animation(g)["samplers"][c]["interpolation"], "LINEAR");
  }
  // Output formats: VEC3 / VEC4 floats.
  const auto& acc = g.json["accessors"];
  EXPECT_EQ(acc[sampler_of(g, 2, "translation")["output"].get<int>()]["type"], "VEC3");
  EXPECT_EQ(acc[sampler_of(g, 2, "rotation")["output"].get<int>()]["type"], "VEC4");
  EXPECT_EQ(acc[sampler_of(g, 2, "rotation")["output"].get<int>()]["componentType"], 5126);
  EXPECT_EQ(g.json["asset"]["generator"], "shardkit simulate 0.1.0");
}

TEST(WriteAnimation, EveryFrameIsAKeyAtIOverFps) {
  const Glb g = parse_glb(encode(make_scene(), make_track(11, 10)));
  const auto& samplers = animation(g)["samplers"];
  const int input = samplers[0]["input"];
  for (const auto& s : samplers) EXPECT_EQ(s["input"], input);  // one shared time accessor
  const std::vector<float> times = g.values<float>(input);
  ASSERT_EQ(times.size(), 11u);
  for (int i = 0; i < 11; ++i) EXPECT_EQ(times[i], static_cast<float>(i / 10.0)) << i;
  const auto& a = g.json["accessors"][input];
  EXPECT_EQ(a["min"], nlohmann::json::array({0.0}));
  EXPECT_EQ(a["max"], nlohmann::json::array({static_cast<double>(1.0f)}));
  // Values are the track's, as floats.
  const std::vector<float> t = key_values(g, 3, "translation");
  ASSERT_EQ(t.size(), 33u);
  EXPECT_EQ(t[3 * 10 + 1], static_cast<float>(4 - 4.9));
}

TEST(WriteAnimation, NodesKeepTheirRestTranslation) {
  const PartsScene s = make_scene();
  const Glb g = parse_glb(encode(s, make_track()));
  for (int i = 0; i < 3; ++i) {
    const Vec3 c = s.parts[i].centre_of_mass;
    EXPECT_EQ(g.json["nodes"][1 + i]["translation"], nlohmann::json::array({c.x, c.y, c.z}));
    EXPECT_FALSE(g.json["nodes"][1 + i].contains("rotation"));
  }
}

TEST(WriteAnimation, QuaternionsAreUnitAndSignConsistent) {
  Track t = make_track(5, 10);
  // Half-turn steps written with alternating signs and lengths: as given, consecutive
  // dots are negative, so a componentwise blend would go the long way.
  for (int i = 0; i < 5; ++i) {
    Quat q = about_z(0.4 * i);
    const double k = (i % 2 ? -3.0 : 0.5);
    t.pieces[1].rotation[i] = {q.x * k, q.y * k, q.z * k, q.w * k};
  }
  const Glb g = parse_glb(encode(make_scene(), t));
  const std::vector<float> q = key_values(g, 2, "rotation");
  ASSERT_EQ(q.size(), 20u);
  for (int i = 0; i < 5; ++i) {
    const float* a = &q[4 * i];
    EXPECT_NEAR(std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2] + a[3] * a[3]), 1.0, 1e-6);
    EXPECT_NEAR(a[2], std::sin(0.2 * i), 1e-7) << i;  // all on the first's side
    EXPECT_NEAR(a[3], std::cos(0.2 * i), 1e-7) << i;
    if (i > 0) {
      const float* b = &q[4 * (i - 1)];
      EXPECT_GE(a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3], 0.0f);
    }
  }
}

TEST(WriteAnimation, ToleranceDropsKeysThatInterpolationReproduces) {
  const Glb g = parse_glb(encode(make_scene(), make_track(11, 10), 1e-6));
  const std::vector<float> ends = {0.0f, 1.0f};
  // At rest: two keys, and both channels share the [first, last] time accessor.
  EXPECT_EQ(key_times(g, 1, "translation"), ends);
  EXPECT_EQ(key_times(g, 1, "rotation"), ends);
  EXPECT_EQ(sampler_of(g, 1, "translation")["input"], sampler_of(g, 1, "rotation")["input"]);
  EXPECT_EQ(key_values(g, 1, "rotation"), (std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1}));
  // Constant velocity: LINEAR is exact. Constant spin: slerp would be exact too, but
  // a player that interpolates quaternion components (Blender) is not, so some keys stay.
  EXPECT_EQ(key_times(g, 2, "translation"), ends);
  EXPECT_GT(key_times(g, 2, "rotation").size(), 2u);
  EXPECT_LT(key_times(g, 2, "rotation").size(), 11u);
  EXPECT_EQ(sampler_of(g, 1, "translation")["input"], sampler_of(g, 2, "translation")["input"]);
  // A parabola and an accelerating spin keep every frame at this tolerance.
  EXPECT_EQ(key_times(g, 3, "translation").size(), 11u);
  EXPECT_EQ(key_times(g, 3, "rotation").size(), 11u);
}

// Every frame of a reduced channel is within the tolerance of LINEAR between its keys.
void expect_reproduced(const std::vector<float>& times, const std::vector<float>& values,
                       const Track& track, double tolerance) {
  ASSERT_GE(times.size(), 2u);
  ASSERT_EQ(values.size(), 3 * times.size());
  std::size_t k = 0;
  for (int i = 0; i < track.frames; ++i) {
    const double t = static_cast<float>(i / track.fps);
    while (k + 2 < times.size() && t > times[k + 1]) ++k;
    const double s = (t - times[k]) / (times[k + 1] - times[k]);
    const Vec3 a{values[3 * k], values[3 * k + 1], values[3 * k + 2]};
    const Vec3 b{values[3 * k + 3], values[3 * k + 4], values[3 * k + 5]};
    EXPECT_LE(length(lerp(a, b, s) - track.pieces[2].translation[i]), tolerance + 1e-5) << i;
  }
}

TEST(WriteAnimation, ParabolaKeepsSomeKeysAtACoarseTolerance) {
  const Track track = make_track(31, 30);
  const double tolerance = 0.01;
  const Glb g = parse_glb(encode(make_scene(), track, tolerance));
  const std::vector<float> times = key_times(g, 3, "translation");
  EXPECT_GT(times.size(), 2u);
  EXPECT_LT(times.size(), 31u);
  EXPECT_EQ(times.front(), 0.0f);
  EXPECT_EQ(times.back(), 1.0f);
  expect_reproduced(times, key_values(g, 3, "translation"), track, tolerance);
  // The y error of a chord of y = -4.9 t^2 over a span d is 4.9 d^2 / 4 <= 0.01:
  // spans of at most 2 frames (d = 2/30), so 16 keys for 30 intervals.
  EXPECT_EQ(times.size(), 16u);
}

TEST(WriteAnimation, RotationToleranceIsAnAngle) {
  // part_002 turns by 2 s^2 rad: over frames a..b the slerp error at the middle is
  // 2 * (d/2)^2 rad for a span of d seconds.
  const Track track = make_track(11, 10);
  const Glb loose = parse_glb(encode(make_scene(), track, 0.021));  // spans of 0.2 s fit
  const Glb tight = parse_glb(encode(make_scene(), track, 0.019));  // they do not
  EXPECT_EQ(key_times(loose, 3, "rotation").size(), 6u);
  EXPECT_EQ(key_times(tight, 3, "rotation").size(), 11u);
}

TEST(WriteAnimation, LongTrackAtRestIsTwoKeys) {
  // 200000 frames: the doubling search keeps this well under a second.
  Track t = make_track(3);
  t.groups.clear();
  t.pieces.resize(1);
  t.frames = 200000;
  t.pieces[0].translation.assign(t.frames, Vec3{0.1, 1.0 / 3.0, -2.5e-8});
  t.pieces[0].rotation.assign(t.frames, about_z(1));
  const Glb g = parse_glb(encode(make_scene(), t, 1e-9));
  EXPECT_EQ(key_times(g, 1, "translation"), (std::vector<float>{0.0f, static_cast<float>(199999 / 10.0)}));
  EXPECT_EQ(key_times(g, 1, "rotation").size(), 2u);
}

TEST(WriteAnimation, ParticlesExtensionLayout) {
  const Track t = make_track(4, 10);
  const Glb g = parse_glb(encode(make_scene(), t));
  EXPECT_EQ(g.json["extensionsUsed"], nlohmann::json::array({"SHARDKIT_particles"}));
  EXPECT_FALSE(g.json.contains("extensionsRequired"));
  const auto& ext = g.json["extensions"]["SHARDKIT_particles"];
  EXPECT_EQ(ext["fps"], 10.0);
  ASSERT_EQ(ext["groups"].size(), 3u);
  const auto& dust = ext["groups"][0];
  EXPECT_EQ(dust["name"], "dust");
  EXPECT_EQ(dust["frame_counts"], nlohmann::json::array({2, 0, 2, 0}));
  const auto& a = dust["attributes"];
  EXPECT_EQ(g.values<std::uint32_t>(a["id"]), (std::vector<std::uint32_t>{7, 9, 9, 10}));
  EXPECT_EQ(g.json["accessors"][a["id"].get<int>()]["componentType"], 5125);
  EXPECT_EQ(g.values<float>(a["position"]),
            (std::vector<float>{0, 1, 2, 0.5, 0.25, 0, 0, 1, 2, 0.5, 0.25, 0}));
  EXPECT_EQ(g.values<float>(a["velocity"])[1], -1.0f);
  EXPECT_EQ(g.values<float>(a["color"])[1], 0.5f);
  EXPECT_EQ(g.values<float>(a["size"]), (std::vector<float>{0.01f, 0.02f, 0.01f, 0.02f}));
  EXPECT_EQ(g.values<float>(a["alpha"]), (std::vector<float>{1, 0.5, 1, 0.5}));
  EXPECT_EQ(g.values<float>(a["age"]), (std::vector<float>{0, 0.5, 0, 0.5}));
  // Ids past 32 bits: VEC2 of (low, high) words.
  const auto& sparks = ext["groups"][1];
  EXPECT_EQ(sparks["frame_counts"], nlohmann::json::array({0, 0, 0, 2}));
  EXPECT_EQ(g.json["accessors"][sparks["attributes"]["id"].get<int>()]["type"], "VEC2");
  EXPECT_EQ(g.values<std::uint32_t>(sparks["attributes"]["id"]),
            (std::vector<std::uint32_t>{3, 256, 5, 0}));
  // A group that never has a particle has no accessors (they need count >= 1).
  EXPECT_EQ(ext["groups"][2], (nlohmann::json{{"name", "nothing"},
                                              {"frame_counts", {0, 0, 0, 0}}}));
}

TEST(WriteAnimation, WithoutPiecesOrGroupsItIsThePartsFile) {
  Track t = make_track(3);
  t.pieces.clear();
  t.groups.clear();
  const Glb g = parse_glb(encode(make_scene(), t));
  const Glb parts = parse_glb(*encode_parts_scene(make_scene(), GltfContainer::Glb));
  nlohmann::json expected = parts.json;
  expected["asset"]["generator"] = "shardkit simulate 0.1.0";
  EXPECT_EQ(g.json, expected);
  EXPECT_EQ(g.bin, parts.bin);
}

TEST(WriteAnimation, SameInputSameBytes) {
  const std::string dir = test_output_dir("WriteAnimation.SameInputSameBytes");
  const PartsScene s = make_scene();
  const Track t = make_track();
  EXPECT_EQ(encode(s, t, 1e-3), encode(s, t, 1e-3));
  EXPECT_EQ(read_file(write_to(dir, "a.glb", s, t, 1e-3)), encode(s, t, 1e-3));
  EXPECT_EQ(read_file(write_to(dir, "b.gltf", s, t, 0)), encode(s, t, 0, GltfContainer::Gltf));
}

// ---------------------------------------------------------------------------------------
// Errors: the track comes from libsim, so a bad one is an internal error.

std::string encode_error(const Track& t) {
  auto bytes = encode_animated_scene(make_scene(), t, {}, GltfContainer::Glb);
  EXPECT_FALSE(bytes.ok());
  if (bytes.ok()) return "";
  EXPECT_EQ(bytes.error().kind, ErrorKind::Internal);
  return bytes.error().message;
}

TEST(WriteAnimation, BadTracksAreRefused) {
  Track t = make_track(3);
  t.pieces[1].node = "nope";
  EXPECT_EQ(encode_error(t), "track piece 'nope' names no part");
  t = make_track(3);
  t.pieces[2].node = "part_000";
  EXPECT_EQ(encode_error(t), "track has two pieces for part 'part_000'");
  t = make_track(3);
  t.pieces[0].rotation[1] = {0, 0, 0, 0};
  EXPECT_EQ(encode_error(t), "track piece 'part_000' has a zero rotation quaternion");
  t = make_track(3);
  t.pieces[0].translation.pop_back();
  EXPECT_EQ(encode_error(t), "track piece 'part_000' has 2 translations and 3 rotations for 3 frames");
  t = make_track(3);
  t.pieces[1].translation[0].x = 1e39;
  EXPECT_EQ(encode_error(t), "track piece 'part_001': translation does not fit a float");
  t = make_track(3);
  t.groups[0].frames[0].age.pop_back();
  EXPECT_EQ(encode_error(t),
            "particle group 'dust' frame 0: attribute arrays differ in length from id's");
  t = make_track(3);
  t.fps = 0;
  EXPECT_EQ(encode_error(t), "track fps is not a positive finite number");
}

TEST(WriteAnimation, WriteErrorsNameThePath) {
  const std::string dir = test_output_dir("WriteAnimation.WriteErrorsNameThePath");
  Track t = make_track(3);
  t.pieces[1].node = "nope";
  const std::string path = dir + "/bad.glb";
  const Status s = write_animated_scene(make_scene(), t, {}, path);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().message, path + ": track piece 'nope' names no part");
  EXPECT_TRUE(read_file(path).empty());  // nothing written
}

}  // namespace
}  // namespace shardkit::io
