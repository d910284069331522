#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <draco/compression/encode.h>
#include <draco/point_cloud/point_cloud_builder.h>
#include <nlohmann/json.hpp>

#include "gltf_validator.h"
#include "reader_test_util.h"
#include "shardkit/io/read_model.h"

namespace shardkit {
namespace {

using test::put;
using test::write_file;

std::string base64(const std::vector<std::uint8_t>& in) {
  static const char* a = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i < in.size(); i += 3) {
    std::uint32_t n = in[i] << 16 | (i + 1 < in.size() ? in[i + 1] << 8 : 0) |
                      (i + 2 < in.size() ? in[i + 2] : 0);
    out += a[n >> 18 & 63];
    out += a[n >> 12 & 63];
    out += i + 1 < in.size() ? a[n >> 6 & 63] : '=';
    out += i + 2 < in.size() ? a[n & 63] : '=';
  }
  return out;
}

// The unit cube, vertex i at (i & 1, i >> 1 & 1, i >> 2 & 1), wound outward.
const std::vector<std::array<std::uint16_t, 4>> kQuads = {
    {0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};

Vec3 cube_vertex(int i) { return {double(i & 1), double(i >> 1 & 1), double(i >> 2 & 1)}; }

// Buffer: 8 positions, 8 normals (pointing away from the centre), 8 UVs, 36 indices.
std::vector<std::uint8_t> cube_buffer() {
  std::vector<std::uint8_t> b;
  for (int i = 0; i < 8; ++i) {
    Vec3 p = cube_vertex(i);
    for (double c : {p.x, p.y, p.z}) put(b, float(c));
  }
  for (int i = 0; i < 8; ++i) {
    Vec3 n = normalized(cube_vertex(i) - Vec3{0.5, 0.5, 0.5});
    for (double c : {n.x, n.y, n.z}) put(b, float(c));
  }
  for (int i = 0; i < 8; ++i) {
    put(b, float(i) / 8);
    put(b, 0.25f);
  }
  for (const auto& q : kQuads) {
    for (int k : {0, 1, 2, 0, 2, 3}) put(b, q[k]);
  }
  return b;
}

const std::string kPng = std::string("\x89PNG\r\n\x1a\n", 8) + "pixels";

// Node 0 (translate x by 10) has children 1 (the cube) and 2 (the cube mirrored in x,
// by a matrix); a points primitive is skipped with a warning.
std::string cube_gltf() {
  std::vector<std::uint8_t> buffer = cube_buffer();
  std::vector<std::uint8_t> png(kPng.begin(), kPng.end());
  nlohmann::json j = {
      {"asset", {{"version", "2.0"}}},
      {"scene", 0},
      {"scenes", {{{"nodes", {0}}}}},
      {"nodes",
       {{{"translation", {10, 0, 0}}, {"children", {1, 2}}},
        {{"mesh", 0}},
        {{"mesh", 0}, {"matrix", {-1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}}}}},
      {"meshes",
       {{{"primitives",
          {{{"attributes", {{"POSITION", 0}, {"NORMAL", 1}, {"TEXCOORD_0", 2}}},
            {"indices", 3},
            {"material", 0}},
           {{"attributes", {{"POSITION", 0}}}, {"mode", 0}}}}}}},
      {"materials",
       {{{"name", "paint"},
         {"doubleSided", true},
         {"pbrMetallicRoughness",
          {{"baseColorFactor", {0.5, 0.25, 1, 1}},
           {"metallicFactor", 0.125},
           {"baseColorTexture", {{"index", 0}}}}}}}},
      {"textures", {{{"source", 0}}}},
      {"images", {{{"uri", "data:image/png;base64," + base64(png)}}}},
      {"buffers",
       {{{"byteLength", buffer.size()},
         {"uri", "data:application/octet-stream;base64," + base64(buffer)}}}},
      {"bufferViews",
       {{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", 96}},
        {{"buffer", 0}, {"byteOffset", 96}, {"byteLength", 96}},
        {{"buffer", 0}, {"byteOffset", 192}, {"byteLength", 64}},
        {{"buffer", 0}, {"byteOffset", 256}, {"byteLength", 72}}}},
      {"accessors",
       {{{"bufferView", 0}, {"componentType", 5126}, {"count", 8}, {"type", "VEC3"},
         {"min", {0, 0, 0}}, {"max", {1, 1, 1}}},
        {{"bufferView", 1}, {"componentType", 5126}, {"count", 8}, {"type", "VEC3"}},
        {{"bufferView", 2}, {"componentType", 5126}, {"count", 8}, {"type", "VEC2"}},
        {{"bufferView", 3}, {"componentType", 5123}, {"count", 36}, {"type", "SCALAR"}}}}};
  return j.dump(1);
}

TEST(ReadGltf, HierarchyMirrorMaterialsAndDataUris) {
  std::string dir = test::test_output_dir("ReadGltf.Hand");
  std::string path = write_file(dir, "cubes.gltf", cube_gltf());
  Result<Model> model = io::read_model(path);
  ASSERT_TRUE(model.ok()) << model.error().message;
  const Mesh& mesh = model->mesh;
  ASSERT_EQ(mesh.triangles.size(), 24u);
  ASSERT_EQ(mesh.positions.size(), 16u);
  EXPECT_EQ(mesh.positions[1], (Vec3{11, 0, 0}));  // cube vertex 1, translated
  EXPECT_EQ(mesh.positions[9], (Vec3{9, 0, 0}));   // mirrored, then translated

  // Both copies stay outward: each half has a positive signed volume.
  Mesh first = mesh, second = mesh;
  first.triangles.resize(12);
  second.triangles.erase(second.triangles.begin(), second.triangles.begin() + 12);
  EXPECT_NEAR(test::signed_volume6(first), 6.0, 1e-9);  // volume 1, wherever it is
  EXPECT_NEAR(test::signed_volume6(second), 6.0, 1e-9);
  // The mirrored copy's first triangle has its last two corners swapped.
  EXPECT_EQ(mesh.triangles[0], (std::array<std::uint32_t, 3>{0, 4, 6}));
  EXPECT_EQ(mesh.triangles[12], (std::array<std::uint32_t, 3>{8, 14, 12}));

  // Normals: unit, x negated in the mirrored copy; UVs as stored, with the corners.
  ASSERT_EQ(mesh.corner_normals.size(), 72u);
  Vec3 n0 = mesh.corner_normals[0], n12 = mesh.corner_normals[36];
  EXPECT_NEAR(length(n0), 1.0, 1e-12);
  EXPECT_NEAR(n12.x, -n0.x, 1e-7);
  EXPECT_NEAR(n12.y, n0.y, 1e-7);
  ASSERT_EQ(mesh.corner_uvs.size(), 72u);
  EXPECT_EQ(mesh.corner_uvs[1], (Vec2{0.5, 0.25}));   // vertex 4
  EXPECT_EQ(mesh.corner_uvs[37], (Vec2{0.75, 0.25}));  // vertex 6 comes second now

  ASSERT_EQ(model->materials.size(), 1u);
  const Material& m = model->materials[0];
  EXPECT_EQ(m.name, "paint");
  EXPECT_EQ(m.base_color, (std::array<double, 4>{0.5, 0.25, 1, 1}));
  EXPECT_EQ(m.metallic, 0.125);
  EXPECT_EQ(m.roughness, 1.0);  // glTF's default
  EXPECT_TRUE(m.double_sided);
  ASSERT_EQ(m.base_color_image, 0);
  ASSERT_EQ(model->images.size(), 1u);
  EXPECT_EQ(model->images[0].mime_type, "image/png");
  EXPECT_EQ(std::string(model->images[0].bytes.begin(), model->images[0].bytes.end()), kPng);

  ASSERT_EQ(model->warnings.size(), 1u);
  EXPECT_EQ(model->warnings[0],
            path + ": skipped 2 primitive(s) that are points or lines, not triangles");
}

TEST(ReadGltf, NonIndexedStripWithoutMaterial) {
  std::vector<std::uint8_t> b;
  for (float f : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f, 1.f, 1.f, 0.f}) put(b, f);
  nlohmann::json j = {
      {"asset", {{"version", "2.0"}}},
      {"scenes", {{{"nodes", {0}}}}},
      {"nodes", {{{"mesh", 0}}}},
      {"meshes", {{{"primitives", {{{"attributes", {{"POSITION", 0}}}, {"mode", 5}}}}}}},
      {"buffers",
       {{{"byteLength", b.size()}, {"uri", "data:application/octet-stream;base64," + base64(b)}}}},
      {"bufferViews", {{{"buffer", 0}, {"byteLength", b.size()}}}},
      {"accessors", {{{"bufferView", 0}, {"componentType", 5126}, {"count", 4}, {"type", "VEC3"}}}}};
  std::string dir = test::test_output_dir("ReadGltf.Strip");
  Result<Model> model = io::read_model(write_file(dir, "strip.gltf", j.dump()));
  ASSERT_TRUE(model.ok()) << model.error().message;
  using T = std::array<std::uint32_t, 3>;
  EXPECT_EQ(model->mesh.triangles, (std::vector<T>{{0, 1, 2}, {1, 3, 2}}));
  ASSERT_EQ(model->materials.size(), 1u);
  EXPECT_EQ(model->materials[0].name, "default");
  EXPECT_FALSE(model->mesh.has_normals());
}

TEST(ReadGltf, IndexOutOfRangeIsAnError) {
  std::string text = cube_gltf();
  nlohmann::json j = nlohmann::json::parse(text);
  j["accessors"][0]["count"] = 6;  // indices reach vertex 7
  j["accessors"][1]["count"] = 6;
  j["accessors"][2]["count"] = 6;
  std::string dir = test::test_output_dir("ReadGltf.Range");
  std::string path = write_file(dir, "bad.gltf", j.dump());
  Result<Model> model = io::read_model(path);
  ASSERT_FALSE(model.ok());
  EXPECT_EQ(model.error().message, path + ": mesh 0 primitive 0: index 6 out of range (6 vertices)");
}

// World-space bounding box.
std::pair<Vec3, Vec3> bounds(const Mesh& mesh) {
  Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  for (const Vec3& p : mesh.positions) {
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], p[k]);
      hi[k] = std::max(hi[k], p[k]);
    }
  }
  return {lo, hi};
}

TEST(ReadGltf, SharedBoxAsGlbAndDracoAgree) {
  std::string dir = test::shared_meshes_dir();
  if (dir.empty()) GTEST_SKIP() << "no shared meshes";
  Result<Model> plain = io::read_model(dir + "/khronos/Box/glTF-Binary/Box.glb");
  ASSERT_TRUE(plain.ok()) << plain.error().message;
  ASSERT_EQ(plain->mesh.triangles.size(), 12u);
  auto [lo, hi] = bounds(plain->mesh);
  // Box's node rotates the unit box: y and z swap, so z still spans 1.
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(hi[k] - lo[k], 1.0, 1e-6);
  EXPECT_GT(test::signed_volume6(plain->mesh), 0);
  for (const char* file : {"/khronos/Box/glTF-Draco/Box.gltf", "/draco/Box_Draco.glb"}) {
    Result<Model> draco = io::read_model(dir + file);
    ASSERT_TRUE(draco.ok()) << draco.error().message;
    ASSERT_EQ(draco->mesh.triangles.size(), 12u) << file;
    ASSERT_EQ(draco->mesh.positions.size(), 24u) << file;
    auto [dlo, dhi] = bounds(draco->mesh);
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(dlo[k], lo[k], 1e-3) << file;
      EXPECT_NEAR(dhi[k], hi[k], 1e-3) << file;
    }
    EXPECT_NEAR(test::signed_volume6(draco->mesh), 6.0, 1e-2) << file;
    EXPECT_TRUE(draco->mesh.has_normals()) << file;
  }
}

TEST(ReadGltf, SharedDracoMatchesPlainWithinQuantisation) {
  std::string dir = test::shared_meshes_dir();
  if (dir.empty()) GTEST_SKIP() << "no shared meshes";
  for (const char* name : {"Duck", "CesiumMilkTruck"}) {
    std::string base = dir + "/khronos/" + name;
    Result<Model> plain = io::read_model(base + "/glTF-Binary/" + name + ".glb");
    Result<Model> draco = io::read_model(base + "/glTF-Draco/" + name + ".gltf");
    ASSERT_TRUE(plain.ok()) << plain.error().message;
    ASSERT_TRUE(draco.ok()) << draco.error().message;
    EXPECT_EQ(draco->mesh.triangles.size(), plain->mesh.triangles.size()) << name;
    EXPECT_EQ(draco->materials.size(), plain->materials.size()) << name;
    EXPECT_EQ(draco->images.size(), plain->images.size()) << name;
    EXPECT_EQ(draco->mesh.has_uvs(), plain->mesh.has_uvs()) << name;
    auto [lo, hi] = bounds(plain->mesh);
    auto [dlo, dhi] = bounds(draco->mesh);
    double tolerance = 1e-3 * length(hi - lo);
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(dlo[k], lo[k], tolerance) << name;
      EXPECT_NEAR(dhi[k], hi[k], tolerance) << name;
    }
    double v = test::signed_volume6(plain->mesh), dv = test::signed_volume6(draco->mesh);
    EXPECT_NEAR(dv, v, 1e-2 * std::abs(v)) << name;
  }
}

TEST(ReadGltf, SharedInstancingAndNegativeScale) {
  std::string dir = test::shared_meshes_dir();
  if (dir.empty()) GTEST_SKIP() << "no shared meshes";
  Result<Model> model =
      io::read_model(dir + "/khronos/SimpleInstancing/glTF-Binary/SimpleInstancing.glb");
  ASSERT_TRUE(model.ok()) << model.error().message;
  EXPECT_EQ(model->mesh.triangles.size(), 125u * 12u);
  EXPECT_GT(test::signed_volume6(model->mesh), 0);

  model = io::read_model(dir + "/khronos/Duck/glTF-Binary/Duck.glb");
  ASSERT_TRUE(model.ok()) << model.error().message;
  auto [lo, hi] = bounds(model->mesh);
  EXPECT_LT(hi.x - lo.x, 3.0);  // node scale 0.01 applied (local extent about 165)
  ASSERT_EQ(model->images.size(), 1u);
  EXPECT_EQ(model->materials[0].base_color_image, 0);
}

TEST(ReadDrc, PointCloudIsNoFacesError) {
  draco::PointCloudBuilder builder;
  builder.Start(3);
  int position = builder.AddAttribute(draco::GeometryAttribute::POSITION, 3, draco::DT_FLOAT32);
  for (int i = 0; i < 3; ++i) {
    float p[3] = {float(i), 0, 0};
    builder.SetAttributeValueForPoint(position, draco::PointIndex(i), p);
  }
  std::unique_ptr<draco::PointCloud> cloud = builder.Finalize(false);
  ASSERT_TRUE(cloud);
  draco::EncoderBuffer buffer;
  draco::Encoder encoder;
  ASSERT_TRUE(encoder.EncodePointCloudToBuffer(*cloud, &buffer).ok());
  std::string dir = test::test_output_dir("ReadDrc.PointCloud");
  std::string path = write_file(dir, "cloud.drc", std::string(buffer.data(), buffer.size()));
  Result<Model> model = io::read_model(path);
  ASSERT_FALSE(model.ok());
  EXPECT_EQ(model.error().kind, ErrorKind::Input);
  EXPECT_EQ(model.error().message, path + ": no faces: the Draco data holds a point cloud");
}

TEST(ReadDrc, SharedCube) {
  std::string dir = test::shared_meshes_dir();
  if (dir.empty()) GTEST_SKIP() << "no shared meshes";
  Result<Model> model = io::read_model(dir + "/draco/cube_att.drc");
  ASSERT_TRUE(model.ok()) << model.error().message;
  EXPECT_EQ(model->mesh.triangles.size(), 12u);
  EXPECT_TRUE(model->mesh.has_normals());
  EXPECT_TRUE(model->mesh.has_uvs());
  EXPECT_NEAR(test::signed_volume6(model->mesh), 6.0, 1e-3);
  EXPECT_EQ(model->name, "cube_att");
}

}  // namespace
}  // namespace shardkit
