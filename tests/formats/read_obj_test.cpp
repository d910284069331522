#include <gtest/gtest.h>

#include "gltf_validator.h"
#include "reader_test_util.h"
#include "shardkit/io/read_model.h"

namespace shardkit {
namespace {

using test::write_file;

const char* kObj = R"(# a quad and a triangle, two materials
mtllib two.mtl
v 0 0 0
v 1 0 0
v 1 1 0
v 0 1 0
v 0 0 1
vt 0 0
vt 1 0
vt 1 0.25
vt 0 1
vn 0 0 1
g front
usemtl red
f 1/1/1 2/2/1 3/3/1 4/4/1
g side
usemtl blue
f -5/-4 -4/-3 -1/-1
)";

const char* kMtl = R"(newmtl red
Kd 1 0 0
d 0.5
map_Kd tex.png
newmtl blue
Kd 0 0 1
Tr 0.25
)";

const std::string kPng = std::string("\x89PNG\r\n\x1a\n", 8) + "not really pixels";

TEST(ReadObj, MaterialsUvsNormalsQuadAndNegativeIndices) {
  std::string dir = test::test_output_dir("ReadObj.Materials");
  write_file(dir, "two.mtl", kMtl);
  write_file(dir, "tex.png", kPng);
  Result<Model> model = io::read_model(write_file(dir, "quad.obj", kObj));
  ASSERT_TRUE(model.ok()) << model.error().message;
  EXPECT_EQ(model->name, "quad");
  EXPECT_TRUE(model->warnings.empty());
  const Mesh& mesh = model->mesh;
  ASSERT_EQ(mesh.positions.size(), 5u);
  EXPECT_EQ(mesh.positions[4], (Vec3{0, 0, 1}));
  using T = std::array<std::uint32_t, 3>;
  ASSERT_EQ(mesh.triangles, (std::vector<T>{{0, 1, 2}, {0, 2, 3}, {0, 1, 4}}));
  EXPECT_EQ(mesh.triangle_material, (std::vector<std::uint32_t>{0, 0, 1}));

  ASSERT_EQ(model->materials.size(), 2u);
  EXPECT_EQ(model->materials[0].name, "red");
  EXPECT_EQ(model->materials[0].base_color, (std::array<double, 4>{1, 0, 0, 0.5}));
  EXPECT_EQ(model->materials[0].base_color_image, 0);
  EXPECT_EQ(model->materials[0].roughness, 1.0);
  EXPECT_EQ(model->materials[0].metallic, 0.0);
  EXPECT_EQ(model->materials[1].base_color, (std::array<double, 4>{0, 0, 1, 0.75}));
  EXPECT_EQ(model->materials[1].base_color_image, -1);
  ASSERT_EQ(model->images.size(), 1u);
  EXPECT_EQ(model->images[0].mime_type, "image/png");
  EXPECT_EQ(std::string(model->images[0].bytes.begin(), model->images[0].bytes.end()), kPng);

  // UVs flipped into glTF's convention: v' = 1 - v.
  ASSERT_EQ(mesh.corner_uvs.size(), 9u);
  EXPECT_EQ(mesh.corner_uvs[0], (Vec2{0, 1}));
  EXPECT_EQ(mesh.corner_uvs[1], (Vec2{1, 1}));
  EXPECT_EQ(mesh.corner_uvs[2], (Vec2{1, 0.75}));
  EXPECT_EQ(mesh.corner_uvs[8], (Vec2{0, 0}));  // vt 4 = (0, 1)
  // The triangle without vn gets its geometric normal.
  ASSERT_EQ(mesh.corner_normals.size(), 9u);
  EXPECT_EQ(mesh.corner_normals[0], (Vec3{0, 0, 1}));
  EXPECT_EQ(mesh.corner_normals[5], (Vec3{0, 0, 1}));
  EXPECT_EQ(mesh.corner_normals[6], (Vec3{0, -1, 0}));
  EXPECT_EQ(mesh.corner_normals[8], (Vec3{0, -1, 0}));
}

TEST(ReadObj, MissingMtlAndTextureAreWarnings) {
  std::string dir = test::test_output_dir("ReadObj.Missing");
  Result<Model> model = io::read_model(write_file(dir, "quad.obj", kObj));
  ASSERT_TRUE(model.ok()) << model.error().message;
  ASSERT_FALSE(model->warnings.empty());
  EXPECT_NE(model->warnings[0].find("two.mtl not read"), std::string::npos) << model->warnings[0];
  ASSERT_EQ(model->materials.size(), 1u);
  EXPECT_EQ(model->materials[0].name, "default");
  EXPECT_EQ(model->materials[0].base_color, (std::array<double, 4>{1, 1, 1, 1}));
  EXPECT_EQ(model->materials[0].metallic, 0.0);
  EXPECT_EQ(model->materials[0].roughness, 1.0);
  EXPECT_EQ(model->mesh.triangles.size(), 3u);

  write_file(dir, "two.mtl", kMtl);  // now the MTL is there but tex.png is not
  model = io::read_model(dir + "/quad.obj");
  ASSERT_TRUE(model.ok());
  ASSERT_EQ(model->warnings.size(), 1u);
  EXPECT_EQ(model->warnings[0], dir + "/quad.obj: texture tex.png not read (No such file or directory)");
  EXPECT_EQ(model->materials[0].base_color_image, -1);
  EXPECT_TRUE(model->images.empty());
}

TEST(ReadObj, NoFacesIsAnEmptyModelAndNoNormalsStayEmpty) {
  std::string dir = test::test_output_dir("ReadObj.NoFaces");
  Result<Model> model = io::read_model(write_file(dir, "points.obj", "v 0 0 0\nv 1 0 0\n"));
  ASSERT_TRUE(model.ok()) << model.error().message;
  EXPECT_EQ(model->mesh.positions.size(), 2u);
  EXPECT_TRUE(model->mesh.triangles.empty());
  EXPECT_EQ(model->materials.size(), 1u);

  model = io::read_model(write_file(dir, "tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"));
  ASSERT_TRUE(model.ok());
  EXPECT_FALSE(model->mesh.has_normals());
  EXPECT_FALSE(model->mesh.has_uvs());
}

TEST(ReadObj, IndexOutOfRangeIsAnError) {
  std::string dir = test::test_output_dir("ReadObj.Range");
  std::string path = write_file(dir, "bad.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n");
  Result<Model> model = io::read_model(path);
  ASSERT_FALSE(model.ok());
  EXPECT_EQ(model.error().kind, ErrorKind::Input);
  EXPECT_EQ(model.error().message, path + ": a face uses vertex 4 but the file has 3 vertices");
}

}  // namespace
}  // namespace shardkit
