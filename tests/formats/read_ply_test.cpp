#include <gtest/gtest.h>

#include <sstream>

#include "gltf_validator.h"
#include "reader_test_util.h"
#include "shardkit/io/read_model.h"

namespace shardkit {
namespace {

using test::put;
using test::write_bytes;
using test::write_file;

// Five vertices (with an unknown scalar and an unknown list to read past), an
// unknown element, one quad with per-corner texcoords, and a tristrip element whose
// -1 starts a second strip.
const std::vector<std::array<float, 3>> kVertices = {
    {0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.5f, 0.5f, 1}};
const std::vector<float> kQuadUvs = {0, 0, 1, 0, 1, 1, 0, 1};
const std::vector<int> kStrip = {0, 1, 4, 2, -1, 2, 3, 4};

std::string header(const std::string& format) {
  return "ply\nformat " + format + " 1.0\ncomment made by a test\n"
         "element vertex 5\nproperty float x\nproperty float y\nproperty float z\n"
         "property uchar quality\nproperty list uchar int junk\n"
         "element edge 1\nproperty int vertex1\nproperty int vertex2\n"
         "element face 1\nproperty list uchar int vertex_indices\n"
         "property list uchar float texcoord\nproperty uchar red\n"
         "element tristrips 1\nproperty list int int vertex_indices\nend_header\n";
}

std::string ascii_ply() {
  std::ostringstream out;
  out << header("ascii");
  for (const auto& v : kVertices) out << v[0] << " " << v[1] << " " << v[2] << " 7 2 10 11\n";
  out << "0 1\n4 0 1 2 3 8";
  for (float f : kQuadUvs) out << " " << f;
  out << " 255\n" << kStrip.size();
  for (int i : kStrip) out << " " << i;
  out << "\n";
  return out.str();
}

std::vector<std::uint8_t> binary_ply(bool big) {
  std::string text = header(big ? "binary_big_endian" : "binary_little_endian");
  std::vector<std::uint8_t> out(text.begin(), text.end());
  for (const auto& v : kVertices) {
    for (float f : v) put(out, f, big);
    put<std::uint8_t>(out, 7);
    put<std::uint8_t>(out, 2);
    put<std::int32_t>(out, 10, big);
    put<std::int32_t>(out, 11, big);
  }
  put<std::int32_t>(out, 0, big);
  put<std::int32_t>(out, 1, big);
  put<std::uint8_t>(out, 4);
  for (int i : {0, 1, 2, 3}) put<std::int32_t>(out, i, big);
  put<std::uint8_t>(out, 8);
  for (float f : kQuadUvs) put(out, f, big);
  put<std::uint8_t>(out, 255);
  put<std::int32_t>(out, static_cast<std::int32_t>(kStrip.size()), big);
  for (int i : kStrip) put<std::int32_t>(out, i, big);
  return out;
}

void expect_test_mesh(const Result<Model>& model) {
  ASSERT_TRUE(model.ok()) << model.error().message;
  const Mesh& mesh = model->mesh;
  ASSERT_EQ(mesh.positions.size(), 5u);
  EXPECT_EQ(mesh.positions[4], (Vec3{0.5, 0.5, 1}));
  using T = std::array<std::uint32_t, 3>;
  // Quad fan, then strip 0 1 4 2 -> (0 1 4) (1 2 4), strip 2 3 4 -> (2 3 4).
  EXPECT_EQ(mesh.triangles, (std::vector<T>{{0, 1, 2}, {0, 2, 3}, {0, 1, 4}, {1, 2, 4}, {2, 3, 4}}));
  ASSERT_EQ(mesh.corner_uvs.size(), 15u);
  EXPECT_EQ(mesh.corner_uvs[0], (Vec2{0, 1}));  // (0,0) with v flipped
  EXPECT_EQ(mesh.corner_uvs[1], (Vec2{1, 1}));
  EXPECT_EQ(mesh.corner_uvs[2], (Vec2{1, 0}));
  EXPECT_EQ(mesh.corner_uvs[5], (Vec2{0, 0}));  // corner 3: (0,1) flipped
  EXPECT_EQ(mesh.corner_uvs[6], (Vec2{0, 0}));  // strips have none: (0,0)
  EXPECT_FALSE(mesh.has_normals());
  ASSERT_EQ(model->materials.size(), 1u);
  EXPECT_EQ(model->materials[0].name, "default");
  EXPECT_EQ(mesh.triangle_material, std::vector<std::uint32_t>(5, 0));
}

TEST(ReadPly, AsciiLittleAndBigEndianAgree) {
  std::string dir = test::test_output_dir("ReadPly.Encodings");
  expect_test_mesh(io::read_model(write_file(dir, "a.ply", ascii_ply())));
  expect_test_mesh(io::read_model(write_bytes(dir, "le.ply", binary_ply(false))));
  expect_test_mesh(io::read_model(write_bytes(dir, "be.ply", binary_ply(true))));
}

TEST(ReadPly, VertexNormalsAndUvs) {
  std::string dir = test::test_output_dir("ReadPly.VertexAttributes");
  std::string ply =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty double x\nproperty double y\n"
      "property double z\nproperty float nx\nproperty float ny\nproperty float nz\n"
      "property float s\nproperty float t\nelement face 1\nproperty list uchar uint vertex_index\n"
      "end_header\n0 0 0 0 0 1 0 0\n1 0 0 0 0 1 1 0\n0 1 0 0 0 1 0 0.25\n3 0 1 2\n";
  Result<Model> model = io::read_model(write_file(dir, "tri.ply", ply));
  ASSERT_TRUE(model.ok()) << model.error().message;
  ASSERT_EQ(model->mesh.corner_normals.size(), 3u);
  EXPECT_EQ(model->mesh.corner_normals[2], (Vec3{0, 0, 1}));
  EXPECT_EQ(model->mesh.corner_uvs[2], (Vec2{0, 0.75}));
  EXPECT_EQ(model->name, "tri");
}

TEST(ReadPly, IndexOutOfRangeIsAnError) {
  std::string dir = test::test_output_dir("ReadPly.Range");
  std::string path = write_file(dir, "bad.ply",
                                "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                                "property float y\nproperty float z\nelement face 1\n"
                                "property list uchar int vertex_indices\nend_header\n"
                                "0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n");
  Result<Model> model = io::read_model(path);
  ASSERT_FALSE(model.ok());
  EXPECT_EQ(model.error().kind, ErrorKind::Input);
  EXPECT_EQ(model.error().message, path + ": vertex index 3 out of range (3 vertices) in element face");
}

TEST(ReadPly, TruncatedBinaryIsAnError) {
  std::string dir = test::test_output_dir("ReadPly.Truncated");
  std::vector<std::uint8_t> bytes = binary_ply(false);
  bytes.resize(bytes.size() - 10);  // into the tristrips
  std::string path = write_bytes(dir, "cut.ply", bytes);
  Result<Model> model = io::read_model(path);
  ASSERT_FALSE(model.ok());
  EXPECT_EQ(model.error().message, path + ": unexpected end of file in element tristrips");

  bytes = binary_ply(false);
  bytes.resize(header("binary_little_endian").size() + 5 * 22 + 8 + 3);
  path = write_bytes(dir, "cut_face.ply", bytes);
  model = io::read_model(path);
  ASSERT_FALSE(model.ok());
  EXPECT_EQ(model.error().message, path + ": unexpected end of file in element face");
}

TEST(ReadPly, SharedCubeWithCornerTexcoords) {
  std::string dir = test::shared_meshes_dir();
  if (dir.empty()) GTEST_SKIP() << "no shared meshes";
  Result<Model> model = io::read_model(dir + "/draco/cube_att.ply");
  ASSERT_TRUE(model.ok()) << model.error().message;
  EXPECT_EQ(model->mesh.triangles.size(), 12u);
  EXPECT_EQ(model->mesh.positions.size(), 24u);
  EXPECT_TRUE(model->mesh.has_uvs());
  EXPECT_TRUE(model->mesh.has_normals());
  EXPECT_GT(test::signed_volume6(model->mesh), 0);
}

}  // namespace
}  // namespace shardkit
