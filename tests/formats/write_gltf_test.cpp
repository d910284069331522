// Tests for the glTF/GLB writer. The output is parsed back with tinygltf directly (and
// nlohmann json for the raw text), never with Shardkit's own reader, so a reader bug
// cannot hide a writer bug.
#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

// Must match formats/gltf_common/src/gltf_load.cpp, which compiles the implementation: these
// change TinyGLTF's inline member initialisers.
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#include <tiny_gltf.h>

#include "gltf_validator.h"
#include "parts_fixture.h"
#include "shardkit/io/write_gltf.h"
#include "shardkit/model.h"

namespace shardkit::io {
namespace {

using test::PassesGltfValidator;
using test::test_output_dir;

using test::parts::kPng1x1;
using test::parts::make_part;

constexpr std::uint32_t kStone = 0, kPaint = 1, kInterior = 2;

// A unit cube centred on the origin with flat per-face normals and per-face UVs.
// Faces whose outward normal is +z use `top_material`, the rest `side_material`.
Mesh cube(std::uint32_t side_material, std::uint32_t top_material) {
  Mesh m;
  for (int i = 0; i < 8; ++i) {
    m.positions.push_back({(i & 1) ? 0.5 : -0.5, (i & 2) ? 0.5 : -0.5, (i & 4) ? 0.5 : -0.5});
  }
  test::parts::add_box_faces(m, {{{0, 0}, {1, 0}, {1, 1}, {0, 1}}}, side_material, top_material);
  return m;
}

// A tetrahedron without UVs; one corner normal is zero (the writer must repair it) and
// the face opposite vertex 0 is a cap.
Mesh tetrahedron() {
  Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  m.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  m.triangle_material = {kPaint, kPaint, kPaint, kInterior};
  for (const auto& t : m.triangles) {
    const Vec3 n = normalized(cross(m.positions[t[1]] - m.positions[t[0]],
                                    m.positions[t[2]] - m.positions[t[0]]));
    for (int c = 0; c < 3; ++c) m.corner_normals.push_back(n * 3.0);  // not unit: renormalised
  }
  m.corner_normals[4] = {0, 0, 0};
  return m;
}

PartsScene make_scene() {
  PartsScene s;
  s.root_name = "bunny";
  Material stone{"stone", {0.8, 0.7, 0.6, 1}, 0.0, 0.9, 0, false};
  Material paint{"paint", {0.1, 0.2, 0.9, 1}, 0.5, 0.4, -1, true};
  Material interior{"interior", {0.5, 0.5, 0.5, 1}, 0.0, 1.0, -1, false};
  s.materials = {stone, paint, interior};
  s.interior_material = kInterior;
  s.images = {{"stone_albedo", "image/png", kPng1x1}};
  s.parts.push_back(make_part("part_000", cube(kStone, kInterior), {0.1, 1.0 / 3.0, -2.5e-8}));
  s.parts.push_back(make_part("part_001", tetrahedron(), {2, 0, 0}));
  s.provenance.tool_version = "0.1.0";
  s.provenance.options = {"--plane", "1,0,0,0", "--density", "2"};
  s.provenance.inputs = {{"mesh", "bunny.glb", "0123abcd"}};
  return s;
}

std::vector<std::uint8_t> encode(const PartsScene& s, GltfContainer c = GltfContainer::Glb) {
  auto bytes = encode_parts_scene(s, c);
  EXPECT_TRUE(bytes.ok()) << bytes.error().message;
  return bytes.ok() ? *bytes : std::vector<std::uint8_t>{};
}

bool keep_image_bytes(tinygltf::Image* image, const int, std::string*, std::string*, int, int,
                      const unsigned char* bytes, int size, void*) {
  image->image.assign(bytes, bytes + size);
  return true;
}

tinygltf::Model load_glb(const std::vector<std::uint8_t>& bytes) {
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(keep_image_bytes, nullptr);
  tinygltf::Model model;
  std::string err, warn;
  const bool ok = loader.LoadBinaryFromMemory(&model, &err, &warn, bytes.data(),
                                              static_cast<unsigned>(bytes.size()));
  EXPECT_TRUE(ok) << err;
  EXPECT_EQ(warn, "");
  return model;
}

std::string write_to(const std::string& dir, const std::string& name, const PartsScene& s) {
  const std::string path = dir + "/" + name;
  const Status status = write_parts_scene(s, path);
  EXPECT_TRUE(status.ok()) << status.error().message;
  return path;
}

std::vector<std::uint8_t> read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

template <class T>
std::vector<T> accessor_values(const tinygltf::Model& m, int accessor_index) {
  const auto& a = m.accessors[accessor_index];
  const auto& view = m.bufferViews[a.bufferView];
  const auto& buffer = m.buffers[view.buffer];
  const std::size_t n = a.count * tinygltf::GetNumComponentsInType(a.type);
  std::vector<T> out(n);
  std::memcpy(out.data(), buffer.data.data() + view.byteOffset + a.byteOffset, n * sizeof(T));
  return out;
}

std::vector<std::uint32_t> indices_of(const tinygltf::Model& m, const tinygltf::Primitive& p) {
  const int type = m.accessors[p.indices].componentType;
  if (type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT) {
    return accessor_values<std::uint32_t>(m, p.indices);
  }
  auto narrow = accessor_values<std::uint16_t>(m, p.indices);
  return {narrow.begin(), narrow.end()};
}

std::uint64_t bits(double v) { return std::bit_cast<std::uint64_t>(v); }

// Exact equality including the sign of zero.
void expect_same_double(const tinygltf::Value& v, double expected, const std::string& what) {
  ASSERT_TRUE(v.IsNumber()) << what;
  EXPECT_EQ(bits(v.GetNumberAsDouble()), bits(expected)) << what << ": " << v.GetNumberAsDouble();
}

// ---------------------------------------------------------------------------------------

TEST(WriteGltf, GlbAndGltfPassTheValidator) {
  const std::string dir = test_output_dir("WriteGltf.GlbAndGltfPassTheValidator");
  const PartsScene s = make_scene();
  EXPECT_TRUE(PassesGltfValidator(write_to(dir, "scene.glb", s)));
  EXPECT_TRUE(PassesGltfValidator(write_to(dir, "scene.gltf", s)));
}

TEST(WriteGltf, ContainerFollowsTheExtension) {
  const std::string dir = test_output_dir("WriteGltf.ContainerFollowsTheExtension");
  const PartsScene s = make_scene();
  EXPECT_EQ(read_file(write_to(dir, "a.glb", s)), encode(s, GltfContainer::Glb));
  EXPECT_EQ(read_file(write_to(dir, "b.gltf", s)), encode(s, GltfContainer::Gltf));
  EXPECT_EQ(read_file(write_to(dir, "c.GLTF", s)), encode(s, GltfContainer::Gltf));
  EXPECT_EQ(read_file(write_to(dir, "d.bin", s)), encode(s, GltfContainer::Glb));
  // "-" writes GLB to stdout; its bytes are encode(Glb), checked here without writing.
  const auto glb = encode(s, GltfContainer::Glb);
  ASSERT_GE(glb.size(), 12u);
  EXPECT_EQ(std::string(glb.begin(), glb.begin() + 4), "glTF");
}

TEST(WriteGltf, SceneRootAndPartNodes) {
  const PartsScene s = make_scene();
  const tinygltf::Model m = load_glb(encode(s));
  EXPECT_EQ(m.asset.version, "2.0");
  EXPECT_EQ(m.asset.generator, "shardkit fracture 0.1.0");
  ASSERT_EQ(m.scenes.size(), 1u);
  EXPECT_EQ(m.defaultScene, 0);
  ASSERT_EQ(m.scenes[0].nodes, std::vector<int>{0});
  ASSERT_EQ(m.nodes.size(), 3u);
  const auto& root = m.nodes[0];
  EXPECT_EQ(root.name, "bunny");
  EXPECT_TRUE(root.translation.empty() && root.rotation.empty() && root.scale.empty() &&
              root.matrix.empty());
  EXPECT_EQ(root.mesh, -1);
  ASSERT_EQ(root.children, (std::vector<int>{1, 2}));
  for (int i = 0; i < 2; ++i) {
    const auto& node = m.nodes[root.children[i]];
    const Part& part = s.parts[i];
    EXPECT_EQ(node.name, part.name);
    ASSERT_GE(node.mesh, 0);
    EXPECT_EQ(m.meshes[node.mesh].name, part.name);
    ASSERT_EQ(node.translation.size(), 3u);
    for (int k = 0; k < 3; ++k) EXPECT_EQ(bits(node.translation[k]), bits(part.centre_of_mass[k]));
  }
}

TEST(WriteGltf, AssetExtras) {
  const tinygltf::Model m = load_glb(encode(make_scene()));
  const auto& extras = m.asset.extras;
  ASSERT_TRUE(extras.IsObject());
  EXPECT_EQ(extras.Get("tool_version").Get<std::string>(), "0.1.0");
  const auto& options = extras.Get("options");
  ASSERT_TRUE(options.IsArray());
  ASSERT_EQ(options.ArrayLen(), 4u);
  EXPECT_EQ(options.Get(0).Get<std::string>(), "--plane");
  EXPECT_EQ(options.Get(3).Get<std::string>(), "2");
  const auto& inputs = extras.Get("inputs");
  ASSERT_TRUE(inputs.IsArray());
  ASSERT_EQ(inputs.ArrayLen(), 1u);
  EXPECT_EQ(inputs.Get(0).Get("role").Get<std::string>(), "mesh");
  EXPECT_EQ(inputs.Get(0).Get("name").Get<std::string>(), "bunny.glb");
  EXPECT_EQ(inputs.Get(0).Get("hash").Get<std::string>(), "0123abcd");
}

TEST(WriteGltf, OnePrimitivePerMaterialCapsLast) {
  const tinygltf::Model m = load_glb(encode(make_scene()));
  ASSERT_EQ(m.meshes.size(), 2u);
  const auto& cube = m.meshes[0].primitives;
  ASSERT_EQ(cube.size(), 2u);
  EXPECT_EQ(cube[0].material, 0);
  EXPECT_EQ(cube[1].material, 2);
  const auto& tet = m.meshes[1].primitives;
  ASSERT_EQ(tet.size(), 2u);
  EXPECT_EQ(tet[0].material, 1);
  EXPECT_EQ(tet[1].material, 2);
  for (const auto& p : cube) EXPECT_EQ(p.mode, TINYGLTF_MODE_TRIANGLES);
  // 10 side triangles and 2 cap triangles; 5 faces x 4 corners and 1 face x 4.
  EXPECT_EQ(m.accessors[cube[0].indices].count, 30u);
  EXPECT_EQ(m.accessors[cube[1].indices].count, 6u);
  EXPECT_EQ(m.accessors[cube[0].attributes.at("POSITION")].count, 20u);
  EXPECT_EQ(m.accessors[cube[1].attributes.at("POSITION")].count, 4u);
  EXPECT_EQ(cube[0].attributes.count("TEXCOORD_0"), 1u);
  // The tetrahedron has no UVs and an untextured material: no TEXCOORD_0.
  EXPECT_EQ(tet[0].attributes.count("TEXCOORD_0"), 0u);
  EXPECT_EQ(tet[0].attributes.count("NORMAL"), 1u);
}

TEST(WriteGltf, FlatShadedCubeHas24Vertices) {
  PartsScene s = make_scene();
  s.parts.resize(1);
  s.parts[0].mesh = cube(kStone, kStone);
  const tinygltf::Model m = load_glb(encode(s));
  ASSERT_EQ(m.meshes[0].primitives.size(), 1u);
  const auto& p = m.meshes[0].primitives[0];
  EXPECT_EQ(m.accessors[p.attributes.at("POSITION")].count, 24u);
  EXPECT_EQ(m.accessors[p.attributes.at("NORMAL")].count, 24u);
  EXPECT_EQ(m.accessors[p.attributes.at("TEXCOORD_0")].count, 24u);
  EXPECT_EQ(m.accessors[p.indices].count, 36u);
  EXPECT_EQ(m.accessors[p.indices].componentType, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
  // Without normals and UVs the corners weld to the 8 positions.
  s.parts[0].mesh.corner_normals.clear();
  s.parts[0].mesh.corner_uvs.clear();
  s.materials[kStone].base_color_image = -1;
  const tinygltf::Model welded = load_glb(encode(s));
  const auto& q = welded.meshes[0].primitives[0];
  EXPECT_EQ(welded.accessors[q.attributes.at("POSITION")].count, 8u);
  EXPECT_EQ(q.attributes.count("NORMAL"), 0u);
}

TEST(WriteGltf, UvSeamSplitsVertices) {
  PartsScene s = make_scene();
  s.parts.resize(1);
  Mesh quad;
  quad.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  quad.triangles = {{0, 1, 2}, {0, 2, 3}};
  quad.triangle_material = {kStone, kStone};
  quad.corner_normals.assign(6, Vec3{0, 0, 1});
  quad.corner_uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 0}, {1, 1}, {0, 1}};
  s.parts[0].mesh = quad;
  auto vertex_count = [](const PartsScene& scene) {
    const tinygltf::Model m = load_glb(encode(scene));
    return m.accessors[m.meshes[0].primitives[0].attributes.at("POSITION")].count;
  };
  EXPECT_EQ(vertex_count(s), 4u);
  s.parts[0].mesh.corner_uvs[4] = {0.5, 1};  // corner of vertex 2 in the second triangle
  EXPECT_EQ(vertex_count(s), 5u);
}

// Every corner of primitive `p` shows the position (and unit normal direction) that
// the mesh gives it, in the mesh's triangle order and winding.
void expect_corners_match(const tinygltf::Model& m, const tinygltf::Primitive& p,
                          const Mesh& mesh) {
  std::vector<std::size_t> tris;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    if (mesh.triangle_material[t] == static_cast<std::uint32_t>(p.material)) tris.push_back(t);
  }
  const auto pos = accessor_values<float>(m, p.attributes.at("POSITION"));
  const auto nrm = accessor_values<float>(m, p.attributes.at("NORMAL"));
  const auto idx = indices_of(m, p);
  ASSERT_EQ(idx.size(), 3 * tris.size());
  for (std::size_t i = 0; i < idx.size(); ++i) {
    const std::size_t corner = 3 * tris[i / 3] + i % 3;
    const Vec3 expected = mesh.positions[mesh.triangles[tris[i / 3]][i % 3]];
    const Vec3 n = normalized(mesh.corner_normals[corner]);
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(pos[3 * idx[i] + k], static_cast<float>(expected[k])) << "corner " << corner;
      if (length(mesh.corner_normals[corner]) > 0) {
        EXPECT_NEAR(nrm[3 * idx[i] + k], n[k], 1e-6);
      }
    }
  }
}

TEST(WriteGltf, TrianglesKeepTheirCornersAndWinding) {
  const PartsScene s = make_scene();
  const tinygltf::Model m = load_glb(encode(s));
  for (int i = 0; i < 2; ++i) {
    for (const auto& p : m.meshes[i].primitives) expect_corners_match(m, p, s.parts[i].mesh);
  }
}

// A cone: 40 triangles around one apex, each with its own flat normal. The apex's
// corners are many more than the small-bucket scan handles, so this covers the sort.
TEST(WriteGltf, HighValenceVertexDedupes) {
  PartsScene s = make_scene();
  s.parts.resize(1);
  Mesh cone;
  constexpr std::uint32_t kSides = 40;
  cone.positions.push_back({0, 0, 1});
  for (std::uint32_t i = 0; i < kSides; ++i) {
    const double a = 2 * M_PI * i / kSides;
    cone.positions.push_back({std::cos(a), std::sin(a), 0});
  }
  for (std::uint32_t i = 0; i < kSides; ++i) {
    const std::array<std::uint32_t, 3> t{0, 1 + i, 1 + (i + 1) % kSides};
    cone.triangles.push_back(t);
    cone.triangle_material.push_back(kPaint);
    const Vec3 apex = cone.positions[t[0]];
    const Vec3 n = cross(cone.positions[t[1]] - apex, cone.positions[t[2]] - apex);
    for (int c = 0; c < 3; ++c) cone.corner_normals.push_back(n);
  }
  s.parts[0].mesh = cone;
  tinygltf::Model m = load_glb(encode(s));
  auto count = [&] {
    return m.accessors[m.meshes[0].primitives[0].attributes.at("POSITION")].count;
  };
  EXPECT_EQ(count(), 3u * kSides);  // nothing shared: every face has its own normal
  expect_corners_match(m, m.meshes[0].primitives[0], cone);
  // Smooth apex (one normal for every apex corner), flat rim: the apex welds.
  for (std::uint32_t i = 0; i < kSides; ++i) s.parts[0].mesh.corner_normals[3 * i] = {0, 0, 1};
  m = load_glb(encode(s));
  EXPECT_EQ(count(), 2u * kSides + 1);
  expect_corners_match(m, m.meshes[0].primitives[0], s.parts[0].mesh);
  // Every other apex corner gets a second normal: two apex vertices.
  for (std::uint32_t i = 0; i < kSides; i += 2) s.parts[0].mesh.corner_normals[3 * i] = {0, 1, 1};
  m = load_glb(encode(s));
  EXPECT_EQ(count(), 2u * kSides + 2);
  expect_corners_match(m, m.meshes[0].primitives[0], s.parts[0].mesh);
}

TEST(WriteGltf, NormalsAreUnitAndZeroNormalsRepaired) {
  const tinygltf::Model m = load_glb(encode(make_scene()));
  for (const auto& mesh : m.meshes) {
    for (const auto& p : mesh.primitives) {
      const auto n = accessor_values<float>(m, p.attributes.at("NORMAL"));
      for (std::size_t i = 0; i < n.size(); i += 3) {
        const double len = std::sqrt(double(n[i]) * n[i] + double(n[i + 1]) * n[i + 1] +
                                     double(n[i + 2]) * n[i + 2]);
        EXPECT_NEAR(len, 1.0, 1e-6);
      }
    }
  }
  // Tetrahedron triangle 1 (0,1,3) lies in y = 0 and faces -y; its corner 1 was zero.
  // With every corner of that face repaired to the same value, it has 3 vertices.
  const auto& p = m.meshes[1].primitives[0];
  const auto n = accessor_values<float>(m, p.attributes.at("NORMAL"));
  const auto idx = indices_of(m, p);
  for (int c = 3; c < 6; ++c) {
    EXPECT_EQ(n[3 * idx[c] + 0], 0.0f);
    EXPECT_EQ(n[3 * idx[c] + 1], -1.0f);
    EXPECT_EQ(n[3 * idx[c] + 2], 0.0f);
  }
}

TEST(WriteGltf, DegenerateTriangleGetsDefaultNormal) {
  PartsScene s = make_scene();
  s.parts.resize(1);
  Mesh& mesh = s.parts[0].mesh;
  mesh.positions.push_back({7, 7, 7});
  const std::uint32_t v = static_cast<std::uint32_t>(mesh.positions.size() - 1);
  mesh.triangles.push_back({v, v, v});
  mesh.triangle_material.push_back(kPaint);
  for (int c = 0; c < 3; ++c) {
    mesh.corner_normals.push_back({NAN, 0, 0});
    mesh.corner_uvs.push_back({0, 0});
  }
  const auto bytes = encode(s);
  const tinygltf::Model m = load_glb(bytes);
  const auto& p = m.meshes[0].primitives[1];
  ASSERT_EQ(p.material, static_cast<int>(kPaint));
  EXPECT_EQ(accessor_values<float>(m, p.attributes.at("NORMAL")), (std::vector<float>{0, 0, 1}));
  const std::string dir = test_output_dir("WriteGltf.DegenerateTriangleGetsDefaultNormal");
  EXPECT_TRUE(PassesGltfValidator(write_to(dir, "degenerate.glb", s)));
}

TEST(WriteGltf, PositionBoundsMatchTheWrittenFloats) {
  PartsScene s = make_scene();
  s.parts[0].mesh.positions[7] = {0.1, 0.2, 0.3};  // not representable in float
  const tinygltf::Model m = load_glb(encode(s));
  for (const auto& mesh : m.meshes) {
    for (const auto& p : mesh.primitives) {
      const auto& a = m.accessors[p.attributes.at("POSITION")];
      const auto pos = accessor_values<float>(m, p.attributes.at("POSITION"));
      ASSERT_EQ(a.minValues.size(), 3u);
      ASSERT_EQ(a.maxValues.size(), 3u);
      for (int k = 0; k < 3; ++k) {
        float lo = pos[k], hi = pos[k];
        for (std::size_t i = k; i < pos.size(); i += 3) {
          lo = std::min(lo, pos[i]);
          hi = std::max(hi, pos[i]);
        }
        EXPECT_EQ(a.minValues[k], double(lo));
        EXPECT_EQ(a.maxValues[k], double(hi));
      }
    }
  }
  const std::string dir = test_output_dir("WriteGltf.PositionBoundsMatchTheWrittenFloats");
  EXPECT_TRUE(PassesGltfValidator(write_to(dir, "bounds.glb", s)));
}

// n disjoint-ish triangles touching exactly `vertices` positions, no normals or UVs.
PartsScene scene_with_vertices(std::uint32_t vertices) {
  PartsScene s = make_scene();
  s.parts.resize(1);
  Mesh mesh;
  for (std::uint32_t i = 0; i < vertices; ++i) {
    mesh.positions.push_back({double(i % 300), double(i / 300), 0});
  }
  std::uint32_t i = 0;
  for (; i + 3 <= vertices; i += 3) mesh.triangles.push_back({i, i + 1, i + 2});
  if (i < vertices) mesh.triangles.push_back({0, 1, vertices - 1});
  if (i + 1 < vertices) mesh.triangles.push_back({0, vertices - 2, 1});
  mesh.triangle_material.assign(mesh.triangles.size(), kPaint);
  s.parts[0].mesh = std::move(mesh);
  return s;
}

TEST(WriteGltf, IndexTypeSwitchesAt65536Vertices) {
  const std::string dir = test_output_dir("WriteGltf.IndexTypeSwitchesAt65536Vertices");
  for (std::uint32_t n : {65535u, 65536u}) {
    const PartsScene s = scene_with_vertices(n);
    const tinygltf::Model m = load_glb(encode(s));
    const auto& p = m.meshes[0].primitives[0];
    EXPECT_EQ(m.accessors[p.attributes.at("POSITION")].count, n);
    const int expected = n < 65536 ? TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT
                                   : TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
    EXPECT_EQ(m.accessors[p.indices].componentType, expected) << n;
    const auto idx = indices_of(m, p);
    EXPECT_EQ(*std::max_element(idx.begin(), idx.end()), n - 1);
    EXPECT_TRUE(PassesGltfValidator(write_to(dir, std::to_string(n) + ".glb", s)));
  }
}

TEST(WriteGltf, PartExtrasRoundTripExactly) {
  const PartsScene s = make_scene();
  for (GltfContainer c : {GltfContainer::Glb, GltfContainer::Gltf}) {
    tinygltf::Model m;
    if (c == GltfContainer::Glb) {
      m = load_glb(encode(s, c));
    } else {
      const auto text = encode(s, c);
      tinygltf::TinyGLTF loader;
      loader.SetImageLoader(keep_image_bytes, nullptr);
      std::string err, warn;
      const std::string json(text.begin(), text.end());
      ASSERT_TRUE(loader.LoadASCIIFromString(&m, &err, &warn, json.data(),
                                             static_cast<unsigned>(json.size()), ""))
          << err;
    }
    const Part& part = s.parts[0];
    const tinygltf::Value& e = m.nodes[1].extras;
    ASSERT_TRUE(e.IsObject());
    expect_same_double(e.Get("volume"), part.volume, "volume");
    expect_same_double(e.Get("area"), part.area, "area");
    expect_same_double(e.Get("mass"), part.mass, "mass");
    for (int k = 0; k < 3; ++k) {
      expect_same_double(e.Get("centre_of_mass").Get(k), part.centre_of_mass[k], "centre_of_mass");
      expect_same_double(e.Get("bbox_min").Get(k), part.bbox_min[k], "bbox_min");
      expect_same_double(e.Get("bbox_max").Get(k), part.bbox_max[k], "bbox_max");
    }
    ASSERT_EQ(e.Get("inertia").ArrayLen(), 9u);
    for (int k = 0; k < 9; ++k) {
      expect_same_double(e.Get("inertia").Get(k), part.inertia[k], "inertia");
    }
    ASSERT_EQ(e.Get("planes").ArrayLen(), part.planes.size());
    for (std::size_t i = 0; i < part.planes.size(); ++i) {
      for (int k = 0; k < 4; ++k) {
        expect_same_double(e.Get("planes").Get(int(i)).Get(k), part.planes[i][k], "planes");
      }
    }
    ASSERT_TRUE(e.Get("closed").IsBool());
    EXPECT_TRUE(e.Get("closed").Get<bool>());
    ASSERT_TRUE(e.Get("cap_count").IsInt());
    EXPECT_EQ(e.Get("cap_count").Get<int>(), 1);
  }
}

TEST(WriteGltf, MaterialsTexturesAndImages) {
  const PartsScene s = make_scene();
  const tinygltf::Model m = load_glb(encode(s));
  ASSERT_EQ(m.materials.size(), 3u);
  EXPECT_EQ(m.materials[0].name, "stone");
  EXPECT_EQ(m.materials[2].name, "interior");
  const auto& pbr = m.materials[0].pbrMetallicRoughness;
  EXPECT_EQ(pbr.baseColorFactor, (std::vector<double>{0.8, 0.7, 0.6, 1}));
  EXPECT_EQ(pbr.roughnessFactor, 0.9);
  EXPECT_EQ(pbr.baseColorTexture.index, 0);
  EXPECT_EQ(m.materials[1].pbrMetallicRoughness.baseColorTexture.index, -1);
  EXPECT_EQ(m.materials[1].pbrMetallicRoughness.metallicFactor, 0.5);
  EXPECT_TRUE(m.materials[1].doubleSided);
  EXPECT_FALSE(m.materials[0].doubleSided);
  ASSERT_EQ(m.textures.size(), 1u);
  EXPECT_EQ(m.textures[0].source, 0);
  ASSERT_EQ(m.samplers.size(), 1u);
  EXPECT_EQ(m.samplers[0].minFilter, TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_LINEAR);
  EXPECT_EQ(m.samplers[0].magFilter, TINYGLTF_TEXTURE_FILTER_LINEAR);
  EXPECT_EQ(m.samplers[0].wrapS, TINYGLTF_TEXTURE_WRAP_REPEAT);
  ASSERT_EQ(m.images.size(), 1u);
  EXPECT_EQ(m.images[0].mimeType, "image/png");
  EXPECT_EQ(m.images[0].name, "stone_albedo");
  EXPECT_EQ(m.images[0].image, kPng1x1);
}

TEST(WriteGltf, TexturedMaterialWithoutUvsGetsZeroTexcoords) {
  PartsScene s = make_scene();
  s.parts[0].mesh.corner_uvs.clear();
  const tinygltf::Model m = load_glb(encode(s));
  const auto& p = m.meshes[0].primitives[0];
  ASSERT_EQ(p.attributes.count("TEXCOORD_0"), 1u);
  for (float v : accessor_values<float>(m, p.attributes.at("TEXCOORD_0"))) EXPECT_EQ(v, 0.0f);
  EXPECT_EQ(m.meshes[0].primitives[1].attributes.count("TEXCOORD_0"), 0u);  // untextured cap
  const std::string dir = test_output_dir("WriteGltf.TexturedMaterialWithoutUvsGetsZeroTexcoords");
  EXPECT_TRUE(PassesGltfValidator(write_to(dir, "no_uvs.glb", s)));
}

TEST(WriteGltf, OutputIsDeterministic) {
  for (GltfContainer c : {GltfContainer::Glb, GltfContainer::Gltf}) {
    const PartsScene a = make_scene();
    const PartsScene b = make_scene();
    const auto first = encode(a, c);
    EXPECT_FALSE(first.empty());
    EXPECT_EQ(first, encode(a, c));
    EXPECT_EQ(first, encode(b, c));
  }
}

TEST(WriteGltf, EmptyPartList) {
  PartsScene s = make_scene();
  s.parts.clear();
  s.images.clear();
  s.materials[kStone].base_color_image = -1;
  const tinygltf::Model m = load_glb(encode(s));
  ASSERT_EQ(m.nodes.size(), 1u);
  EXPECT_EQ(m.nodes[0].name, "bunny");
  EXPECT_TRUE(m.nodes[0].children.empty());
  EXPECT_TRUE(m.buffers.empty());
  const std::string dir = test_output_dir("WriteGltf.EmptyPartList");
  EXPECT_TRUE(PassesGltfValidator(write_to(dir, "empty.glb", s)));
  EXPECT_TRUE(PassesGltfValidator(write_to(dir, "empty.gltf", s)));
}

TEST(WriteGltf, PartWithoutTrianglesKeepsItsNode) {
  PartsScene s = make_scene();
  s.parts[0].mesh = Mesh{};
  const tinygltf::Model m = load_glb(encode(s));
  ASSERT_EQ(m.nodes.size(), 3u);
  EXPECT_EQ(m.nodes[1].mesh, -1);
  EXPECT_TRUE(m.nodes[1].extras.IsObject());
  EXPECT_EQ(m.nodes[2].mesh, 0);
  const std::string dir = test_output_dir("WriteGltf.PartWithoutTrianglesKeepsItsNode");
  EXPECT_TRUE(PassesGltfValidator(write_to(dir, "hollow.glb", s)));
}

TEST(WriteGltf, GltfIsPrettyJsonWithDataUri) {
  const auto text = encode(make_scene(), GltfContainer::Gltf);
  const std::string s(text.begin(), text.end());
  EXPECT_NE(s.find("\n  \"asset\": {"), std::string::npos);
  const auto json = nlohmann::json::parse(s);
  const std::string uri = json["buffers"][0]["uri"];
  EXPECT_EQ(uri.rfind("data:application/octet-stream;base64,", 0), 0u);
  EXPECT_EQ(json["buffers"][0]["byteLength"].get<int>() % 4, 0);
}

TEST(WriteGltf, MissingDirectoryIsAnErrorAndWritesNothing) {
  const std::string dir = test_output_dir("WriteGltf.MissingDirectoryIsAnErrorAndWritesNothing");
  const std::string path = dir + "/missing/x.glb";
  const Status status = write_parts_scene(make_scene(), path);
  ASSERT_FALSE(status.ok());
  EXPECT_EQ(status.error().message,
            path + ": cannot write: directory " + dir + "/missing does not exist");
  EXPECT_EQ(status.error().kind, ErrorKind::Input);
  EXPECT_FALSE(std::filesystem::exists(path));
  EXPECT_TRUE(std::filesystem::is_empty(dir));
}

TEST(WriteGltf, InvalidSceneIsAnInternalErrorNamingThePart) {
  const std::string dir = test_output_dir("WriteGltf.InvalidSceneIsAnInternalErrorNamingThePart");
  PartsScene s = make_scene();
  s.parts[1].mesh.triangles[2][1] = 99;
  const std::string path = dir + "/bad.glb";
  const Status status = write_parts_scene(s, path);
  ASSERT_FALSE(status.ok());
  EXPECT_EQ(status.error().kind, ErrorKind::Internal);
  EXPECT_EQ(status.error().message,
            path + ": part_001: triangle 2 uses a vertex index out of range");
  EXPECT_TRUE(std::filesystem::is_empty(dir));

  PartsScene t = make_scene();
  t.parts[0].volume = NAN;
  const auto result = encode_parts_scene(t, GltfContainer::Glb);
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.error().message, "part_000: volume, area or mass is not finite");

  PartsScene u = make_scene();
  u.parts[0].mesh.triangle_material[0] = 3;
  EXPECT_FALSE(encode_parts_scene(u, GltfContainer::Glb).ok());
}

// A wavy grid part with ~200k triangles, per-corner normals and UVs.
PartsScene big_scene(int n) {
  PartsScene s = make_scene();
  s.parts.resize(1);
  Mesh mesh;
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; j <= n; ++j) {
      mesh.positions.push_back({double(i), double(j), std::sin(i * 0.1) * std::cos(j * 0.1)});
    }
  }
  auto at = [n](int i, int j) { return static_cast<std::uint32_t>(i * (n + 1) + j); };
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      using Tri = std::array<std::uint32_t, 3>;
      for (const Tri& t : {Tri{at(i, j), at(i + 1, j), at(i + 1, j + 1)},
                           Tri{at(i, j), at(i + 1, j + 1), at(i, j + 1)}}) {
        mesh.triangles.push_back(t);
        mesh.triangle_material.push_back((i + j) % 7 == 0 ? kInterior : kStone);
        for (std::uint32_t v : t) {
          const Vec3 p = mesh.positions[v];
          mesh.corner_normals.push_back({-std::cos(p.x * 0.1) * 0.1, 0.1, 1});
          mesh.corner_uvs.push_back({p.x / n, p.y / n});
        }
      }
    }
  }
  s.parts[0].mesh = std::move(mesh);
  return s;
}

TEST(WriteGltf, Encodes200kTrianglesQuickly) {
  const PartsScene s = big_scene(317);  // 2 * 317^2 = 200978 triangles
  ASSERT_GE(s.parts[0].mesh.triangles.size(), 200000u);
  const auto start = std::chrono::steady_clock::now();
  const auto bytes = encode(s);
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  std::printf("encoded %zu triangles in %.1f ms (%zu bytes)\n",
              s.parts[0].mesh.triangles.size(), ms, bytes.size());
  // The target is well under 200 ms in Release; the bound is loose for slow or debug builds.
  EXPECT_LT(ms, 1000.0);
  const tinygltf::Model m = load_glb(bytes);
  std::size_t indices = 0;
  for (const auto& p : m.meshes[0].primitives) indices += m.accessors[p.indices].count;
  EXPECT_EQ(indices, 3 * s.parts[0].mesh.triangles.size());
}

}  // namespace
}  // namespace shardkit::io
