// Tests for read_parts_scene: files written by write_parts_scene come back as the same
// PartsScene (extras bit for bit, positions as their floats), and files that are not
// ours are refused with one line naming what is missing.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "gltf_validator.h"
#include "parts_fixture.h"
#include "shardkit/io/read_parts.h"
#include "shardkit/io/write_animation.h"
#include "shardkit/io/write_gltf.h"

namespace shardkit::io {
namespace {

using test::PassesGltfValidator;
using test::test_output_dir;
using namespace test::parts;

std::uint64_t bits(double v) { return std::bit_cast<std::uint64_t>(v); }

void expect_same(double got, double want, const std::string& what) {
  EXPECT_EQ(bits(got), bits(want)) << what << ": " << got << " vs " << want;
}

void expect_same(const Vec3& got, const Vec3& want, const std::string& what) {
  for (int k = 0; k < 3; ++k) expect_same(got[k], want[k], what + "[" + std::to_string(k) + "]");
}

// Rounds through a float in memory: GCC 12.2 at -O3 was seen to drop an inlined
// (double)(float) pair for two of three components in expect_same_mesh below.
double as_float(double v) {
  volatile float f = static_cast<float>(v);
  return f;
}

void expect_same_extras(const Part& got, const Part& want) {
  const std::string& n = want.name;
  EXPECT_EQ(got.name, want.name);
  expect_same(got.volume, want.volume, n + " volume");
  expect_same(got.area, want.area, n + " area");
  expect_same(got.mass, want.mass, n + " mass");
  expect_same(got.centre_of_mass, want.centre_of_mass, n + " centre_of_mass");
  for (int i = 0; i < 9; ++i) expect_same(got.inertia[i], want.inertia[i], n + " inertia");
  expect_same(got.bbox_min, want.bbox_min, n + " bbox_min");
  expect_same(got.bbox_max, want.bbox_max, n + " bbox_max");
  ASSERT_EQ(got.planes.size(), want.planes.size()) << n;
  for (std::size_t p = 0; p < want.planes.size(); ++p) {
    for (int k = 0; k < 4; ++k) expect_same(got.planes[p][k], want.planes[p][k], n + " plane");
  }
  EXPECT_EQ(got.closed, want.closed) << n;
  EXPECT_EQ(got.cap_count, want.cap_count) << n;
}

// Triangles come back grouped by material, each group in order; every position used
// once is one welded vertex, so the vertex count matches too.
void expect_same_mesh(const Mesh& got, const Mesh& want, const std::string& n) {
  std::vector<std::size_t> order(want.triangles.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return want.triangle_material[a] < want.triangle_material[b];
  });
  ASSERT_EQ(got.triangles.size(), want.triangles.size()) << n;
  ASSERT_EQ(got.triangle_material.size(), want.triangle_material.size()) << n;
  EXPECT_EQ(got.positions.size(), want.positions.size()) << n;
  EXPECT_EQ(got.has_normals(), want.has_normals()) << n;
  EXPECT_EQ(got.has_uvs(), want.has_uvs()) << n;
  for (std::size_t t = 0; t < order.size(); ++t) {
    const std::size_t o = order[t];
    EXPECT_EQ(got.triangle_material[t], want.triangle_material[o]) << n << " triangle " << t;
    for (int c = 0; c < 3; ++c) {
      const Vec3 p = want.positions[want.triangles[o][c]];
      expect_same(got.positions[got.triangles[t][c]], {as_float(p.x), as_float(p.y), as_float(p.z)},
                  n + " corner position");
      if (want.has_normals() && got.has_normals()) {
        const Vec3 d = got.corner_normals[3 * t + c] - normalized(want.corner_normals[3 * o + c]);
        EXPECT_LT(length(d), 1e-7) << n << " normal of triangle " << t;
      }
      if (want.has_uvs() && got.has_uvs()) {
        const Vec2 uv = want.corner_uvs[3 * o + c];
        expect_same(got.corner_uvs[3 * t + c].x, as_float(uv.x), n + " u");
        expect_same(got.corner_uvs[3 * t + c].y, as_float(uv.y), n + " v");
      }
    }
  }
}

void expect_same_scene(const PartsScene& got, const PartsScene& want) {
  EXPECT_EQ(got.root_name, want.root_name);
  EXPECT_EQ(got.materials, want.materials);
  EXPECT_EQ(got.images, want.images);
  EXPECT_EQ(got.interior_material, want.interior_material);
  EXPECT_EQ(got.provenance.tool_version, want.provenance.tool_version);
  EXPECT_EQ(got.provenance.options, want.provenance.options);
  ASSERT_EQ(got.provenance.inputs.size(), want.provenance.inputs.size());
  for (std::size_t i = 0; i < want.provenance.inputs.size(); ++i) {
    EXPECT_EQ(got.provenance.inputs[i].role, want.provenance.inputs[i].role);
    EXPECT_EQ(got.provenance.inputs[i].name, want.provenance.inputs[i].name);
    EXPECT_EQ(got.provenance.inputs[i].hash, want.provenance.inputs[i].hash);
  }
  ASSERT_EQ(got.parts.size(), want.parts.size());
  for (std::size_t i = 0; i < want.parts.size(); ++i) {
    expect_same_extras(got.parts[i], want.parts[i]);
    expect_same_mesh(got.parts[i].mesh, want.parts[i].mesh, want.parts[i].name);
  }
}

std::string write_to(const std::string& dir, const std::string& name, const PartsScene& s) {
  const std::string path = dir + "/" + name;
  const Status status = write_parts_scene(s, path);
  EXPECT_TRUE(status.ok()) << status.error().message;
  return path;
}

PartsScene read_ok(const std::string& path) {
  Result<PartsScene> r = read_parts_scene(path);
  EXPECT_TRUE(r.ok()) << r.error().message;
  return r.ok() ? *r : PartsScene{};
}

std::string read_error(const std::string& path) {
  Result<PartsScene> r = read_parts_scene(path);
  EXPECT_FALSE(r.ok()) << path << " was read";
  if (r.ok()) return "";
  EXPECT_EQ(r.error().kind, ErrorKind::Input);
  return r.error().message;
}

// The scene written as .gltf text, as JSON to edit for the error tests.
nlohmann::ordered_json gltf_json(const PartsScene& s) {
  auto bytes = encode_parts_scene(s, GltfContainer::Gltf);
  EXPECT_TRUE(bytes.ok());
  return nlohmann::ordered_json::parse(bytes->begin(), bytes->end());
}

std::string write_json(const std::string& dir, const std::string& name,
                       const nlohmann::ordered_json& j) {
  const std::string path = dir + "/" + name;
  write_file(path, j.dump());
  return path;
}

// ---------------------------------------------------------------------------------------

TEST(ReadParts, GlbRoundTrip) {
  const std::string dir = test_output_dir("ReadParts.GlbRoundTrip");
  const PartsScene s = make_scene();
  const std::string path = write_to(dir, "parts.glb", s);
  ASSERT_TRUE(PassesGltfValidator(path));
  expect_same_scene(read_ok(path), s);
}

TEST(ReadParts, GltfRoundTrip) {
  const std::string dir = test_output_dir("ReadParts.GltfRoundTrip");
  const PartsScene s = make_scene();
  const std::string path = write_to(dir, "parts.gltf", s);
  ASSERT_TRUE(PassesGltfValidator(path));
  expect_same_scene(read_ok(path), s);
}

TEST(ReadParts, BytesRoundTripAndRewriteIsIdentical) {
  // Reading and writing again gives the same file: nothing is lost that the writer uses.
  const PartsScene s = make_scene();
  auto first = encode_parts_scene(s, GltfContainer::Glb);
  ASSERT_TRUE(first.ok());
  Result<PartsScene> back = read_parts_scene_bytes(*first, "mem.glb");
  ASSERT_TRUE(back.ok()) << back.error().message;
  auto second = encode_parts_scene(*back, GltfContainer::Glb);
  ASSERT_TRUE(second.ok());
  EXPECT_EQ(*first, *second);
}

TEST(ReadParts, PartWithoutTrianglesKeepsItsExtras) {
  const PartsScene s = make_scene();
  auto bytes = encode_parts_scene(s, GltfContainer::Glb);
  ASSERT_TRUE(bytes.ok());
  Result<PartsScene> back = read_parts_scene_bytes(*bytes, "mem.glb");
  ASSERT_TRUE(back.ok()) << back.error().message;
  const Part& empty = back->parts[2];
  EXPECT_TRUE(empty.mesh.triangles.empty());
  EXPECT_TRUE(empty.mesh.positions.empty());
  expect_same(empty.centre_of_mass.z, 1e-12, "centre_of_mass.z");
  EXPECT_FALSE(empty.closed);
}

TEST(ReadParts, SharedPositionsAcrossPrimitivesAreWelded) {
  // The box's top face (interior material) shares its 4 corners with the sides: the
  // writer duplicates them into two primitives, the reader makes them one vertex again.
  const PartsScene s = make_scene();
  auto bytes = encode_parts_scene(s, GltfContainer::Glb);
  const Glb glb = parse_glb(*bytes);
  const auto& prims = glb.json["meshes"][0]["primitives"];
  ASSERT_EQ(prims.size(), 2u);
  const int side_vertices = glb.json["accessors"][prims[0]["attributes"]["POSITION"].get<int>()]["count"];
  EXPECT_EQ(side_vertices, 20);  // 5 faces x 4 corners, split by normal
  Result<PartsScene> back = read_parts_scene_bytes(*bytes, "mem.glb");
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(back->parts[0].mesh.positions.size(), 8u);
}

TEST(ReadParts, TexturedMeshWithoutUvsStaysWithoutUvs) {
  // The writer gives a textured primitive (0, 0) UVs when the mesh has none.
  PartsScene s = make_scene();
  s.parts[0].mesh.corner_uvs.clear();
  auto bytes = encode_parts_scene(s, GltfContainer::Glb);
  Result<PartsScene> back = read_parts_scene_bytes(*bytes, "mem.glb");
  ASSERT_TRUE(back.ok());
  EXPECT_FALSE(back->parts[0].mesh.has_uvs());
  EXPECT_TRUE(back->parts[0].mesh.has_normals());
}

TEST(ReadParts, InteriorMaterialComesFromAssetExtras) {
  PartsScene s = make_scene();
  s.interior_material = 1;  // not the last material: only the asset extras can say so
  auto bytes = encode_parts_scene(s, GltfContainer::Glb);
  EXPECT_EQ(parse_glb(*bytes).json["asset"]["extras"]["interior_material"], 1);
  Result<PartsScene> back = read_parts_scene_bytes(*bytes, "mem.glb");
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(back->interior_material, 1);
}

TEST(ReadParts, WithoutAssetExtrasTheLastMaterialIsInterior) {
  const std::string dir = test_output_dir("ReadParts.WithoutAssetExtrasTheLastMaterialIsInterior");
  auto j = gltf_json(make_scene());
  j["asset"].erase("extras");
  const PartsScene back = read_ok(write_json(dir, "bare.gltf", j));
  EXPECT_EQ(back.interior_material, 2);
  EXPECT_EQ(back.provenance.tool_version, "");
  EXPECT_TRUE(back.provenance.options.empty());
  EXPECT_TRUE(back.provenance.inputs.empty());
  EXPECT_EQ(back.parts.size(), 3u);
}

TEST(ReadParts, ReadsSimulateOutput) {
  // simulate's file is the parts file plus an animation and particles.
  const PartsScene s = make_scene();
  Track track;
  track.fps = 10;
  track.frames = 2;
  track.pieces.push_back({"part_001", {{2, 0, 0}, {2, -1, 0}}, {Quat{}, Quat{0, 0, 1, 0}}});
  track.groups.push_back({"dust", {ParticleSnapshot{}, ParticleSnapshot{}}});
  auto bytes = encode_animated_scene(s, track, {}, GltfContainer::Glb);
  ASSERT_TRUE(bytes.ok()) << bytes.error().message;
  Result<PartsScene> back = read_parts_scene_bytes(*bytes, "sim.glb");
  ASSERT_TRUE(back.ok()) << back.error().message;
  expect_same_scene(*back, s);
}

// ---------------------------------------------------------------------------------------
// Errors.

TEST(ReadParts, AnyGltfWithoutOurExtrasIsRefusedByName) {
  const std::string dir = test_output_dir("ReadParts.AnyGltfWithoutOurExtrasIsRefusedByName");
  auto j = gltf_json(make_scene());
  j["nodes"][1].erase("extras");
  const std::string path = write_json(dir, "plain.gltf", j);
  EXPECT_EQ(read_error(path), path + ": not a Shardkit parts file: node 'part_000' has no extras");
}

TEST(ReadParts, MissingExtrasKeyIsNamed) {
  const std::string dir = test_output_dir("ReadParts.MissingExtrasKeyIsNamed");
  auto j = gltf_json(make_scene());
  j["nodes"][2]["extras"].erase("mass");
  const std::string path = write_json(dir, "parts.gltf", j);
  EXPECT_EQ(read_error(path), path + ": not a Shardkit parts file: node 'part_001' has no extras.mass");
}

TEST(ReadParts, WrongExtrasTypeIsNamed) {
  const std::string dir = test_output_dir("ReadParts.WrongExtrasTypeIsNamed");
  auto j = gltf_json(make_scene());
  j["nodes"][1]["extras"]["inertia"] = {1, 2, 3};
  const std::string a = write_json(dir, "a.gltf", j);
  EXPECT_EQ(read_error(a), a + ": node 'part_000': extras.inertia is not an array of 9 numbers");
  j = gltf_json(make_scene());
  j["nodes"][1]["extras"]["cap_count"] = 1.5;
  const std::string b = write_json(dir, "b.gltf", j);
  EXPECT_EQ(read_error(b), b + ": node 'part_000': extras.cap_count is not an integer");
}

TEST(ReadParts, SceneShapeIsChecked) {
  const std::string dir = test_output_dir("ReadParts.SceneShapeIsChecked");
  auto j = gltf_json(make_scene());
  j["scenes"][0]["nodes"] = {0, 1};
  j["nodes"][0]["children"] = {2, 3};
  const std::string two_roots = write_json(dir, "two_roots.gltf", j);
  EXPECT_EQ(read_error(two_roots),
            two_roots + ": not a Shardkit parts file: the scene has 2 root nodes, not 1");
  j = gltf_json(make_scene());
  j["asset"]["extras"]["interior_material"] = 3;
  const std::string bad_interior = write_json(dir, "bad_interior.gltf", j);
  EXPECT_EQ(read_error(bad_interior),
            bad_interior + ": asset.extras.interior_material is not -1 or a material index below 3");
  j = gltf_json(make_scene());
  j["meshes"][0]["primitives"][0].erase("material");
  const std::string no_material = write_json(dir, "no_material.gltf", j);
  EXPECT_EQ(read_error(no_material),
            no_material + ": not a Shardkit parts file: part 'part_000': primitive 0 has no material");
}

TEST(ReadParts, UnreadableFilesGiveOneLine) {
  const std::string dir = test_output_dir("ReadParts.UnreadableFilesGiveOneLine");
  const std::string missing = dir + "/missing.glb";
  EXPECT_EQ(read_error(missing).rfind(missing + ": cannot open: ", 0), 0u);
  const std::string junk = dir + "/junk.glb";
  write_file(junk, "glTF this is not a GLB");
  const std::string message = read_error(junk);
  EXPECT_EQ(message.rfind(junk + ": ", 0), 0u) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
}

}  // namespace
}  // namespace shardkit::io
