// Bad counts and values in the inputs, through the real tools: each is an input error
// (exit 2) whose one line names the input file and the element, never a crash, an
// allocation of gigabytes, an internal error or a message that blames the output.
// The bad files are made here from a small valid GLB (tests/support/glb_patch.h) or
// from fracture's own parts.
#include <chrono>
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "cli_runner.h"
#include "glb_patch.h"
#include "gltf_validator.h"

namespace shardkit::test {
namespace {

const std::string kExamples = SHARDKIT_EXAMPLES_DIR;
const std::string kRegressions = std::string(SHARDKIT_GOLDENS_DIR) + "/../fuzz/regressions";  // tests/fuzz

// fracture on `glb` written to dir/name; the run.
CliRun fracture_glb(const std::string& dir, const std::string& name, const Glb& glb) {
  write_text(dir + "/" + name, join_glb(glb));
  return run_fracture({dir + "/" + name, "-o", dir + "/out.glb", "--plane", "0,0,1,-0.5", "-q"});
}

void expect_input_error(const CliRun& run, const std::string& err, const std::string& dir) {
  EXPECT_EQ(run.exit_code, 2) << run.err;
  EXPECT_EQ(run.err, err);
  EXPECT_FALSE(file_exists(dir + "/out.glb"));
}

TEST(BadValuesCli, TheCubeGlbItselfFractures) {
  const std::string dir = test_output_dir("BadValuesCli.Cube");
  CliRun run = fracture_glb(dir, "cube.glb", cube_glb());
  EXPECT_EQ(run.exit_code, 0) << run.err;
}

// The tester's SIGSEGV in triangulate_cap: 9e18 in a node matrix.
TEST(BadValuesCli, HugeNodeMatrixEntry) {
  const std::string dir = test_output_dir("BadValuesCli.Matrix");
  Glb glb = cube_glb();
  glb.json["nodes"][0]["matrix"][12] = 9e18;
  expect_input_error(fracture_glb(dir, "in.glb", glb),
                     "fracture: " + dir + "/in.glb: node 0 (Cube): matrix has a non-finite or huge entry\n", dir);
}

// In range node by node, out of range composed.
TEST(BadValuesCli, WorldTransformThatOverflows) {
  const std::string dir = test_output_dir("BadValuesCli.World");
  Glb glb = cube_glb();
  glb.json["nodes"][0].erase("mesh");
  glb.json["nodes"][0]["matrix"] = {1e12, 0, 0, 0, 0, 1e12, 0, 0, 0, 0, 1e12, 0, 0, 0, 0, 1};
  glb.json["nodes"][0]["children"] = {1};
  glb.json["nodes"][1] = {{"name", "Inner"}, {"mesh", 0}, {"scale", {1e12, 1e12, 1e12}}};
  expect_input_error(fracture_glb(dir, "in.glb", glb),
                     "fracture: " + dir +
                         "/in.glb: node 1 (Inner): world transform is degenerate (determinant 0) or has a huge entry\n",
                     dir);
}

TEST(BadValuesCli, ZeroScaleIsDegenerate) {
  const std::string dir = test_output_dir("BadValuesCli.ZeroScale");
  Glb glb = cube_glb();
  glb.json["nodes"][0].erase("matrix");
  glb.json["nodes"][0]["scale"] = {1, 0, 1};
  expect_input_error(fracture_glb(dir, "in.glb", glb),
                     "fracture: " + dir +
                         "/in.glb: node 0 (Cube): world transform is degenerate (determinant 0) or has a huge entry\n",
                     dir);
}

// Each position in range, its product with the node's scale not.
TEST(BadValuesCli, PositionThatOverflowsThroughTheTransform) {
  const std::string dir = test_output_dir("BadValuesCli.Placed");
  Glb glb = cube_glb();
  glb.json["nodes"][0].erase("matrix");
  glb.json["nodes"][0]["scale"] = {1e17, 1e17, 1e17};
  set_float(glb, 0, 7, 2, 100.0f);
  expect_input_error(fracture_glb(dir, "in.glb", glb),
                     "fracture: " + dir +
                         "/in.glb: node 0 (Cube): mesh 0 primitive 0: POSITION 7 is NaN, infinite or beyond 1e18 "
                         "after the node transform\n",
                     dir);
}

// The tester's 8.4 GB and 21 s: an index accessor that claims 2^30 elements; larger
// claims ended in "cannot create std::vector larger than max_size()" (exit 1).
TEST(BadValuesCli, AccessorCountsBeyondTheirBytes) {
  const std::string dir = test_output_dir("BadValuesCli.Count");
  for (std::uint64_t count : {std::uint64_t(1) << 30, std::uint64_t(1) << 62}) {
    Glb glb = cube_glb();
    glb.json["accessors"][2]["count"] = count;
    const auto start = std::chrono::steady_clock::now();
    expect_input_error(fracture_glb(dir, "in.glb", glb),
                       "fracture: " + dir + "/in.glb: mesh 0 primitive 0: accessor 2: claims " + std::to_string(count) +
                           " elements, more than bufferView 2's 72 bytes hold\n",
                       dir);
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 5.0);
  }
}

// An accessor without a bufferView is zeros: nothing backs its count but the file.
TEST(BadValuesCli, AccessorWithoutBytesClaimsTooMuch) {
  const std::string dir = test_output_dir("BadValuesCli.NoView");
  Glb glb = cube_glb();
  glb.json["accessors"][1].erase("bufferView");
  glb.json["accessors"][1]["count"] = std::uint64_t(1) << 40;
  expect_input_error(fracture_glb(dir, "in.glb", glb),
                     "fracture: " + dir + "/in.glb: mesh 0 primitive 0: accessor 1: claims 1099511627776 elements "
                                          "without a bufferView, more than the 232 buffer bytes\n",
                     dir);
}

TEST(BadValuesCli, NonFiniteOrHugeGltfPositions) {
  const std::string dir = test_output_dir("BadValuesCli.Positions");
  for (float bad : {std::nanf(""), std::numeric_limits<float>::infinity(), 3.4e38f}) {
    Glb glb = cube_glb();
    set_float(glb, 0, 3, 1, bad);
    expect_input_error(fracture_glb(dir, "in.glb", glb),
                       "fracture: " + dir + "/in.glb: mesh 0 primitive 0: POSITION 3 is NaN, infinite or beyond 1e18\n",
                       dir);
  }
}

TEST(BadValuesCli, NonFiniteGltfTextureCoordinate) {
  const std::string dir = test_output_dir("BadValuesCli.Uv");
  Glb glb = cube_glb();
  set_float(glb, 1, 5, 0, std::numeric_limits<float>::infinity());
  expect_input_error(fracture_glb(dir, "in.glb", glb),
                     "fracture: " + dir +
                         "/in.glb: mesh 0 primitive 0: TEXCOORD_0 5 is NaN, infinite or beyond the float range\n",
                     dir);
}

// Finite doubles that overflow float used to pass the reader and fail the output
// checks: exit 1, "out.glb: part_000: vertex position is not a finite float".
TEST(BadValuesCli, DoublesBeyondFloatInPly) {
  const std::string dir = test_output_dir("BadValuesCli.Ply");
  const std::string header =
      "ply\nformat ascii 1.0\nelement vertex 4\nproperty double x\nproperty double y\nproperty double z\n"
      "property double u\nproperty double v\nelement face 4\nproperty list uchar int vertex_indices\nend_header\n";
  const std::string faces = "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
  write_text(dir + "/pos.ply", header + "0 0 0 0 0\n1e39 0 0 0 0\n0 1 0 0 0\n0 0 1 0 0\n" + faces);
  expect_input_error(run_fracture({dir + "/pos.ply", "-o", dir + "/out.glb", "-q"}),
                     "fracture: " + dir + "/pos.ply: vertex 1 has a coordinate beyond 1e18\n", dir);
  write_text(dir + "/uv.ply", header + "0 0 0 1e39 0\n1 0 0 0 0\n0 1 0 0 0\n0 0 1 0 0\n" + faces);
  expect_input_error(run_fracture({dir + "/uv.ply", "-o", dir + "/out.glb", "-q"}),
                     "fracture: " + dir +
                         "/uv.ply: triangle 0 corner 0: texture coordinate is NaN, infinite or beyond the float range\n",
                     dir);
}

TEST(BadValuesCli, PlyAndOffCountsBeyondTheirBytes) {
  const std::string dir = test_output_dir("BadValuesCli.TextCounts");
  const std::string ply =
      "ply\nformat binary_little_endian 1.0\nelement vertex 1000000000\nproperty float x\nproperty float y\n"
      "property float z\nend_header\n";
  write_text(dir + "/in.ply", ply + std::string(24, '\0'));
  expect_input_error(run_fracture({dir + "/in.ply", "-o", dir + "/out.glb", "-q"}),
                     "fracture: " + dir +
                         "/in.ply: element vertex claims 1000000000 elements, more than the 24 bytes after the header "
                         "hold\n",
                     dir);
  write_text(dir + "/in.off", "OFF\n4000000000 1 0\n0 0 0\n");
  expect_input_error(run_fracture({dir + "/in.off", "-o", dir + "/out.glb", "-q"}),
                     "fracture: " + dir +
                         "/in.off: the header claims 4000000000 vertices and 1 faces, more than the 6 bytes after it "
                         "hold\n",
                     dir);
}

// Found by the fuzzers (tests/fuzz): an ASCII list length of -5 or 2.5 (ASCII values
// are read as numbers whatever the declared type) was cast to an unsigned integer,
// which is undefined behaviour.
TEST(BadValuesCli, PlyListLengthsThatAreNoWholeNumbers) {
  const std::string dir = test_output_dir("BadValuesCli.PlyLists");
  for (const char* length : {"-5", "2.5"}) {
    write_text(dir + "/in.ply", std::string("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n") +
                                    "property float y\nproperty float z\nelement face 1\nproperty list int int vertex_indices\n" +
                                    "end_header\n0 0 0\n1 0 0\n0 1 0\n" + length + " 0 1 2\n");
    expect_input_error(run_fracture({dir + "/in.ply", "-o", dir + "/out.glb", "-q"}),
                       "fracture: " + dir + "/in.ply: list vertex_indices has length " + length +
                           ", not a whole number from 0 to 2^32-1 in element face\n",
                       dir);
  }
}

// Found by the fuzzers: NaN normals and an infinite MTL colour reached the writer,
// whose checks then blamed the output with exit 1.
TEST(BadValuesCli, NonFiniteNormalsAndMaterialFactors) {
  const std::string dir = test_output_dir("BadValuesCli.NormalsMaterials");
  const std::string tet = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n";
  // tinyobjloader reads 1e400 as infinity (and `nan` as 0).
  write_text(dir + "/normal.obj", tet + "vn 1e400 0 1\nf 1//1 3//1 2//1\nf 1//1 2//1 4//1\nf 1//1 4//1 3//1\nf 2//1 3//1 4//1\n");
  expect_input_error(run_fracture({dir + "/normal.obj", "-o", dir + "/out.glb", "-q"}),
                     "fracture: " + dir +
                         "/normal.obj: triangle 0 corner 0: normal is NaN, infinite or beyond the float range\n",
                     dir);
  write_text(dir + "/colour.mtl", "newmtl red\nKd 1e400 0 0\n");
  write_text(dir + "/colour.obj", "mtllib colour.mtl\nusemtl red\n" + tet + "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n");
  expect_input_error(run_fracture({dir + "/colour.obj", "-o", dir + "/out.glb", "-q"}),
                     "fracture: " + dir +
                         "/colour.obj: material 'red' has a base colour that is NaN, infinite or beyond the float "
                         "range\n",
                     dir);
}

// Found by the fuzzers: 307 bytes whose connectivity header made Draco reserve 2.4 GB.
TEST(BadValuesCli, DracoCountsBeyondTheirBytes) {
  const std::string dir = test_output_dir("BadValuesCli.DracoCounts");
  const std::string drc = read_text(kRegressions + "/drc/claims_2g_faces_in_307_bytes.drc");
  ASSERT_EQ(drc.size(), 307u);
  write_text(dir + "/in.drc", drc);
  CliRun run = run_fracture({dir + "/in.drc", "-o", dir + "/out.glb", "-q"});
  EXPECT_EQ(run.exit_code, 2) << run.err;
  EXPECT_EQ(run.err.rfind("fracture: " + dir + "/in.drc: the Draco data claims ", 0), 0u) << run.err;
  EXPECT_NE(run.err.find(" vertices in 307 bytes (at most 64 a byte)\n"), std::string::npos) << run.err;
}

// Found by the fuzzers: tinygltf 2.7 gave the image callback a bufferView's bytes
// without checking them against the buffer (ASan: heap-buffer-overflow).
TEST(BadValuesCli, ImageBytesBeyondTheirBuffer) {
  const std::string dir = test_output_dir("BadValuesCli.ImageView");
  write_text(dir + "/in.glb", read_text(kRegressions + "/glb/image_view_beyond_buffer.glb"));
  expect_input_error(run_fracture({dir + "/in.glb", "-o", dir + "/out.glb", "--plane", "1,0,0,-0.2", "-q"}),
                     "fracture: " + dir + "/in.glb: image 0: bufferView 2 holds bytes 8 to 1000008, beyond its buffer's 72\n",
                     dir);
}

// Found by the fuzzers: an 84-byte EXR made OpenEXR reserve 2.4 GB as it opened it.
TEST(BadValuesCli, CompareRefusesEXRsItWouldNotBound) {
  const std::string dir = test_output_dir("BadValuesCli.Exr");
  write_text(dir + "/a.exr", read_text(kRegressions + "/exr/multipart_flag_huge_window.exr"));
  const std::string golden = std::string(SHARDKIT_GOLDENS_DIR) + "/ring_parts_160x90.exr";
  CliRun run = run_render({"--compare", dir + "/a.exr", golden});
  EXPECT_EQ(run.exit_code, 2) << run.err;
  EXPECT_EQ(run.err, "render: " + dir + "/a.exr: a tiled, deep or multi-part EXR; only single-part scanline images are read\n");
  // OpenEXR reads a v2f at 8 bytes whatever size is declared; this one said 0, and
  // OpenEXR took the bytes after it as a 2 GB string.
  write_text(dir + "/b.exr", read_text(kRegressions + "/exr/v2f_of_declared_size_0.exr"));
  run = run_render({"--compare", dir + "/b.exr", golden});
  EXPECT_EQ(run.exit_code, 2) << run.err;
  EXPECT_EQ(run.err, "render: " + dir + "/b.exr: the EXR header is damaged (attribute enter of type v2f has size 0)\n");
}

// ---------------------------------------------------------------------------------------
// simulate on fracture's parts with one value patched.

struct PartsFile {
  Glb glb;
  std::string part;      // the first part's name
  int position = -1;     // its first primitive's POSITION accessor
};

PartsFile ring_parts_glb() {
  PartsFile f{split_glb(read_text(ring_parts())), "", -1};
  const nlohmann::json& nodes = f.glb.json["nodes"];
  const int root = f.glb.json["scenes"][0]["nodes"][0];
  const int first = nodes[root]["children"][0];
  f.part = nodes[first]["name"];
  const int mesh = nodes[first]["mesh"];
  f.position = f.glb.json["meshes"][mesh]["primitives"][0]["attributes"]["POSITION"];
  return f;
}

CliRun simulate_text(const std::string& dir, const std::string& glb) {
  write_text(dir + "/parts.glb", glb);
  return run_simulate({dir + "/parts.glb", kExamples + "/scripts/falling_pile.txt", "-o", dir + "/out.glb", "-q"});
}

// The tester's SIGFPE: GMP's mpq_set_d under CGAL's convex hull in libsim.
TEST(BadValuesCli, SimulateRefusesNonFiniteOrHugePartPositions) {
  const std::string dir = test_output_dir("BadValuesCli.SimPositions");
  for (float bad : {std::nanf(""), -std::numeric_limits<float>::infinity(), 3.4e38f}) {
    PartsFile f = ring_parts_glb();
    set_float(f.glb, f.position, 2, 0, bad);
    expect_input_error(simulate_text(dir, join_glb(f.glb)),
                       "simulate: " + dir + "/parts.glb: part '" + f.part + "': primitive 0 POSITION 2 is NaN, " +
                           "infinite or beyond 1e18\n",
                       dir);
  }
}

// Found by the fuzzers: a NaN normal in the parts was accepted.
TEST(BadValuesCli, SimulateRefusesANonFiniteNormal) {
  const std::string dir = test_output_dir("BadValuesCli.SimNormal");
  PartsFile f = ring_parts_glb();
  const nlohmann::json& nodes = f.glb.json["nodes"];
  const int first = nodes[f.glb.json["scenes"][0]["nodes"][0].get<int>()]["children"][0];
  const int normal = f.glb.json["meshes"][nodes[first]["mesh"].get<int>()]["primitives"][0]["attributes"]["NORMAL"];
  set_float(f.glb, normal, 1, 2, std::nanf(""));
  expect_input_error(simulate_text(dir, join_glb(f.glb)),
                     "simulate: " + dir + "/parts.glb: part '" + f.part +
                         "': primitive 0 NORMAL 1 is NaN, infinite or beyond the float range\n",
                     dir);
}

TEST(BadValuesCli, SimulateRefusesAPositionCountBeyondItsBytes) {
  const std::string dir = test_output_dir("BadValuesCli.SimCount");
  PartsFile f = ring_parts_glb();
  f.glb.json["accessors"][f.position]["count"] = std::uint64_t(1) << 40;
  const int view = f.glb.json["accessors"][f.position]["bufferView"];
  const std::size_t bytes = f.glb.json["bufferViews"][view]["byteLength"];
  expect_input_error(simulate_text(dir, join_glb(f.glb)),
                     "simulate: " + dir + "/parts.glb: part '" + f.part + "': primitive 0 POSITION: accessor " +
                         std::to_string(f.position) + ": claims 1099511627776 elements, more than bufferView " +
                         std::to_string(view) + "'s " + std::to_string(bytes) + " bytes hold\n",
                     dir);
}

}  // namespace
}  // namespace shardkit::test
