#include <gtest/gtest.h>

#include "gltf_validator.h"
#include "reader_test_util.h"
#include "shardkit/io/read_model.h"

namespace shardkit {
namespace {

using test::put;
using test::write_bytes;
using test::write_file;

const char* kAsciiStl = R"(solid two
  facet normal 0 0 1
    outer loop
      vertex 0 0 0
      vertex 1 0 0
      vertex 0 1 0
    endloop
  endfacet
  facet normal 0 0 0
    outer loop
      vertex 1 0 0
      vertex 1 1 0
      vertex 0 1 0.5e0
    endloop
  endfacet
endsolid two
)";

std::vector<std::uint8_t> binary_stl(const std::string& header, std::uint32_t claimed,
                                     std::uint32_t facets) {
  std::vector<std::uint8_t> out(header.begin(), header.end());
  out.resize(80, ' ');
  put(out, claimed);
  for (std::uint32_t t = 0; t < facets; ++t) {
    for (float f : {0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, float(t)}) put(out, f);
    put<std::uint16_t>(out, 0);
  }
  return out;
}

TEST(ReadStl, Ascii) {
  std::string dir = test::test_output_dir("ReadStl.Ascii");
  Result<Model> model = io::read_model(write_file(dir, "two.stl", kAsciiStl));
  ASSERT_TRUE(model.ok()) << model.error().message;
  const Mesh& mesh = model->mesh;
  ASSERT_EQ(mesh.triangles.size(), 2u);
  ASSERT_EQ(mesh.positions.size(), 6u);  // 3 per facet, not welded
  EXPECT_EQ(mesh.positions[5], (Vec3{0, 1, 0.5}));
  EXPECT_EQ(mesh.triangles[1], (std::array<std::uint32_t, 3>{3, 4, 5}));
  EXPECT_FALSE(mesh.has_normals());
  EXPECT_EQ(model->materials.size(), 1u);
}

TEST(ReadStl, BinaryEvenWhenTheHeaderSaysSolid) {
  std::string dir = test::test_output_dir("ReadStl.Binary");
  for (const std::string header : {"binary header", "solid pretending to be ascii"}) {
    Result<Model> model = io::read_model(write_bytes(dir, "b.stl", binary_stl(header, 3, 3)));
    ASSERT_TRUE(model.ok()) << model.error().message;
    ASSERT_EQ(model->mesh.triangles.size(), 3u) << header;
    EXPECT_EQ(model->mesh.positions[8], (Vec3{0, 1, 2})) << header;
    EXPECT_TRUE(model->warnings.empty());
  }
}

TEST(ReadStl, TruncatedBinaryIsAnError) {
  std::string dir = test::test_output_dir("ReadStl.Truncated");
  for (const std::string header : {"binary", "solid x"}) {
    std::string path = write_bytes(dir, "cut.stl", binary_stl(header, 2, 1));
    Result<Model> model = io::read_model(path);
    ASSERT_FALSE(model.ok()) << header;
    EXPECT_EQ(model.error().kind, ErrorKind::Input);
    EXPECT_EQ(model.error().message,
              path + ": truncated binary STL: the header says 2 triangles but the file holds 1");
  }
}

TEST(ReadStl, BrokenAsciiIsAnError) {
  std::string dir = test::test_output_dir("ReadStl.BrokenAscii");
  std::string path = write_file(dir, "bad.stl",
                                "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 zero\n");
  Result<Model> model = io::read_model(path);
  ASSERT_FALSE(model.ok());
  EXPECT_EQ(model.error().message, path + ": ASCII STL: expected a coordinate, found 'zero'");
}

const char* kOff = R"(# made by hand
OFF
# counts follow
5 3 0
0 0 0
1 0 0
1 1 0  # a comment after a vertex
0 1 0

0.5 0.5 1
4 0 1 2 3 255 0 0
3 0 1 4
3 1 2 4 0.5 0.5 0.5 1
)";

TEST(ReadOff, PolygonCommentsAndColours) {
  std::string dir = test::test_output_dir("ReadOff.Basic");
  Result<Model> model = io::read_model(write_file(dir, "shape.off", kOff));
  ASSERT_TRUE(model.ok()) << model.error().message;
  using T = std::array<std::uint32_t, 3>;
  EXPECT_EQ(model->mesh.triangles, (std::vector<T>{{0, 1, 2}, {0, 2, 3}, {0, 1, 4}, {1, 2, 4}}));
  EXPECT_EQ(model->mesh.positions[4], (Vec3{0.5, 0.5, 1}));
  EXPECT_FALSE(model->mesh.has_normals());
  EXPECT_EQ(model->name, "shape");
}

TEST(ReadOff, NoffNormalsAndCountsOnTheKeywordLine) {
  std::string dir = test::test_output_dir("ReadOff.Noff");
  Result<Model> model = io::read_model(
      write_file(dir, "n.off", "NOFF 3 1 0\n0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 0 1\n3 0 1 2\n"));
  ASSERT_TRUE(model.ok()) << model.error().message;
  ASSERT_EQ(model->mesh.corner_normals.size(), 3u);
  EXPECT_EQ(model->mesh.corner_normals[1], (Vec3{0, 0, 1}));
}

TEST(ReadOff, IndexOutOfRangeAndTruncationAreErrors) {
  std::string dir = test::test_output_dir("ReadOff.Errors");
  std::string path = write_file(dir, "bad.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n");
  Result<Model> model = io::read_model(path);
  ASSERT_FALSE(model.ok());
  EXPECT_EQ(model.error().message, path + ": vertex index 3 out of range (3 vertices) in face 0");
  path = write_file(dir, "short.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n");
  model = io::read_model(path);
  ASSERT_FALSE(model.ok());
  EXPECT_EQ(model.error().message, path + ": unexpected end of file in the vertices");
}

}  // namespace
}  // namespace shardkit
