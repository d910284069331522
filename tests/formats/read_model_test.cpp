// Format selection and the messages every reader shares.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "gltf_validator.h"
#include "reader_test_util.h"
#include "shardkit/io/read_model.h"

namespace shardkit {
namespace {

using test::write_file;

TEST(ReadModel, MissingFile) {
  std::string path = test::test_output_dir("ReadModel.Missing") + "/missing.obj";
  Result<Model> model = io::read_model(path);
  ASSERT_FALSE(model.ok());
  EXPECT_EQ(model.error().kind, ErrorKind::Input);
  EXPECT_EQ(model.error().message, path + ": cannot open: No such file or directory");
}

TEST(ReadModel, UnknownExtensionAndContent) {
  std::string dir = test::test_output_dir("ReadModel.Unknown");
  std::string path = write_file(dir, "x.abc", "hello, not a mesh\n");
  Result<Model> model = io::read_model(path);
  ASSERT_FALSE(model.ok());
  EXPECT_EQ(model.error().kind, ErrorKind::Input);
  EXPECT_EQ(model.error().message,
            path + ": unknown mesh format (expected .obj, .ply, .stl, .off, .gltf, .glb or .drc)");
}

TEST(ReadModel, ContentDecidesWhenTheExtensionSaysNothing) {
  std::string dir = test::test_output_dir("ReadModel.Sniff");
  std::string path = write_file(dir, "mesh.dat", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  Result<Model> model = io::read_model(path);
  ASSERT_TRUE(model.ok()) << model.error().message;
  EXPECT_EQ(model->mesh.triangles.size(), 1u);
  EXPECT_EQ(model->name, "mesh");

  EXPECT_EQ(io::sniff_format({'p', 'l', 'y', '\n'}), "ply");
  EXPECT_EQ(io::sniff_format({'g', 'l', 'T', 'F', 2, 0, 0, 0}), "glb");
  std::string obj = "# c\nv 0 0 0\n";
  EXPECT_EQ(io::sniff_format(std::vector<std::uint8_t>(obj.begin(), obj.end())), "obj");
  std::string stl = "solid x\nendsolid x\n";
  EXPECT_EQ(io::sniff_format(std::vector<std::uint8_t>(stl.begin(), stl.end())), "stl");
  EXPECT_EQ(io::format_from_extension("/a/b/Model.GLB"), "glb");
  EXPECT_EQ(io::format_from_extension("noext"), "");
}

TEST(ReadModel, ExplicitFormatOverridesTheExtension) {
  std::string dir = test::test_output_dir("ReadModel.Explicit");
  std::string path = write_file(dir, "tri.txt", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  Result<Model> model = io::read_model(path, {.format = "obj"});
  ASSERT_TRUE(model.ok()) << model.error().message;
  EXPECT_EQ(model->mesh.triangles.size(), 1u);
  model = io::read_model(path, {.format = "xyz"});
  ASSERT_FALSE(model.ok());
}

TEST(ReadModel, BytesUseTheDisplayName) {
  std::string text = "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 9\n";
  Result<Model> model = io::read_model_bytes(std::vector<std::uint8_t>(text.begin(), text.end()),
                                             "stdin", ".", "");
  ASSERT_FALSE(model.ok());
  EXPECT_EQ(model.error().message, "stdin: vertex index 9 out of range (3 vertices) in face 0");
}

TEST(ReadModel, StandardInputIsSniffed) {
  std::string dir = test::test_output_dir("ReadModel.Stdin");
  std::string path = write_file(dir, "in.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  ASSERT_NE(std::freopen(path.c_str(), "rb", stdin), nullptr);
  Result<Model> model = io::read_model("-");
  ASSERT_TRUE(model.ok()) << model.error().message;
  EXPECT_EQ(model->name, "stdin");
  EXPECT_EQ(model->mesh.triangles.size(), 1u);
}

// Non-finite and huge coordinates are the input's fault, named by the reader (they
// used to pass through to libfracture).
TEST(ReadModel, NonFiniteAndHugeCoordinatesAreInputErrors) {
  std::string dir = test::test_output_dir("ReadModel.NaN");
  std::string path = write_file(dir, "nan.off", "OFF\n3 1 0\n0 0 0\n1 inf 0\n0 1 -inf\n3 0 1 2\n");
  Result<Model> model = io::read_model(path);
  ASSERT_FALSE(model.ok());
  EXPECT_EQ(model.error().kind, ErrorKind::Input);
  EXPECT_EQ(model.error().message, path + ": vertex 1 has a non-finite coordinate (NaN or Inf)");
  path = write_file(dir, "huge.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 2e18\n3 0 1 2\n");
  model = io::read_model(path);
  ASSERT_FALSE(model.ok());
  EXPECT_EQ(model.error().message, path + ": vertex 2 has a coordinate beyond 1e18");
}

}  // namespace
}  // namespace shardkit
