// The fracture command line end to end: files in, files out, exit codes, messages.
#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_runner.h"
#include "gltf_validator.h"
#include "invariants.h"
#include "shapes.h"
#include "shardkit/io/read_model.h"

namespace shardkit::test {
namespace {

using json = nlohmann::json;

const std::string kRing = std::string(SHARDKIT_EXAMPLES_DIR) + "/data/ring.obj";

std::string off_text(const Mesh& m) {
  std::string s = "OFF\n" + std::to_string(m.positions.size()) + " " + std::to_string(m.triangles.size()) + " 0\n";
  char line[128];
  for (const Vec3& p : m.positions) {
    std::snprintf(line, sizeof line, "%.17g %.17g %.17g\n", p.x, p.y, p.z);
    s += line;
  }
  for (const auto& t : m.triangles) s += "3 " + std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]) + "\n";
  return s;
}

// The world-space volume of a GLB as read back (float positions plus node translations).
double glb_volume(const std::string& path) {
  Result<Model> model = io::read_model(path);
  EXPECT_TRUE(model.ok()) << (model.ok() ? "" : model.error().message);
  return model.ok() ? signed_volume(model->mesh) : 0;
}

TEST(FractureCli, HelpAndVersion) {
  CliRun help = run_fracture({"--help"});
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("Usage: fracture INPUT -o OUTPUT.glb PATTERN [options]"), std::string::npos);
  EXPECT_NE(help.out.find("Exit codes: 0 success, 1 internal error, 2 usage or input error, 3 out of memory."),
            std::string::npos);
  EXPECT_NE(help.out.find("130 (SIGINT) and 143 (SIGTERM): stopped"), std::string::npos);
  CliRun version = run_fracture({"--version"});
  EXPECT_EQ(version.exit_code, 0);
  EXPECT_EQ(version.out.rfind("fracture (shardkit) ", 0), 0u);
  EXPECT_NE(version.out.find("-ffp-contract=off"), std::string::npos);
}

TEST(FractureCli, CutsTheDemoRing) {
  const std::string dir = test_output_dir("FractureCli.CutsTheDemoRing");
  const std::string glb = dir + "/ring.glb", report = dir + "/ring.json";
  CliRun run = run_fracture({kRing, "-o", glb, "--report", report, "--plane", "0,0,1,-0.1", "--plane",
                             "1,0,0,-0.3", "--plane", "0,1,0,0.2", "-q"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(run.err, "");
  EXPECT_TRUE(PassesGltfValidator(glb));
  json r = json::parse(read_text(report));
  EXPECT_EQ(r["part_count"], 8);  // two rings, each cut into four arcs
  EXPECT_EQ(r["mesh"]["closed"], true);
  EXPECT_LE(r["volume_error"].get<double>(), 1e-9);
  for (const auto& p : r["parts"]) {
    EXPECT_EQ(p["closed"], true) << p["name"];
    EXPECT_GE(p["cap_count"].get<int>(), 1) << p["name"];
  }
  // The ring (examples/data/make_ring.py) is symmetric about the origin in x and y.
  ASSERT_TRUE(r["input_bbox"].contains("min") && r["input_bbox"].contains("max"));
  for (int axis = 0; axis < 2; ++axis)
    EXPECT_NEAR(r["input_centre_of_mass"][axis].get<double>(), 0, 1e-9) << axis;
  for (const char* phase : {"read", "weld", "cut", "cap", "components", "write"})
    EXPECT_TRUE(r["timings"].contains(phase)) << phase;
  // Measured from the GLB itself: float positions, so float rounding.
  const double input = r["input_volume"].get<double>();
  EXPECT_NEAR(glb_volume(glb), input, 1e-6 * input);
}

TEST(FractureCli, WritesGltfTextWhenAsked) {
  const std::string dir = test_output_dir("FractureCli.GltfText");
  const std::string gltf = dir + "/ring.gltf";
  ASSERT_EQ(run_fracture({kRing, "-o", gltf, "--plane", "0,0,1,0"}).exit_code, 0);
  EXPECT_EQ(read_text(gltf).substr(0, 1), "{");
  EXPECT_TRUE(PassesGltfValidator(gltf));
}

TEST(FractureCli, StreamsStdinToStdout) {
  const std::string dir = test_output_dir("FractureCli.Streams");
  write_text(dir + "/cube.off", off_text(cube_mesh({0, 0, 0}, {1, 1, 1})));
  CliRun run = run_fracture({"-", "--format", "off", "-o", "-", "--plane", "1,0,0,-0.5"}, dir + "/cube.off");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  ASSERT_GT(run.out.size(), 12u);
  EXPECT_EQ(run.out.substr(0, 4), "glTF");
  write_text(dir + "/from_stdout.glb", run.out);
  EXPECT_TRUE(PassesGltfValidator(dir + "/from_stdout.glb"));
  CliRun report = run_fracture({dir + "/cube.off", "-o", dir + "/cube.glb", "--report", "-", "--plane", "1,0,0,-0.5"});
  ASSERT_EQ(report.exit_code, 0);
  EXPECT_EQ(json::parse(report.out)["part_count"], 2);
}

// An OBJ on standard input finds its .mtl through --side-files, and messages name
// standard input once.
TEST(FractureCli, StdinObjReadsItsMaterialsFromSideFiles) {
  const std::string dir = test_output_dir("FractureCli.SideFiles");
  std::filesystem::create_directories(dir + "/materials");
  write_text(dir + "/materials/cube.mtl", "newmtl brick\nKd 0.5 0.25 0.125\n");
  std::string obj = "mtllib cube.mtl\nusemtl brick\n";
  const Mesh cube = cube_mesh({0, 0, 0}, {1, 1, 1});
  for (const Vec3& p : cube.positions)
    obj += "v " + std::to_string(p.x) + " " + std::to_string(p.y) + " " + std::to_string(p.z) + "\n";
  for (const auto& t : cube.triangles)
    obj += "f " + std::to_string(t[0] + 1) + " " + std::to_string(t[1] + 1) + " " + std::to_string(t[2] + 1) + "\n";
  write_text(dir + "/cube.obj", obj);
  const std::vector<std::string> args{"-", "--format", "obj", "-o", dir + "/cube.glb", "--plane", "1,0,0,-0.5"};
  std::vector<std::string> with_folder = args;
  with_folder.insert(with_folder.end(), {"--side-files", dir + "/materials"});
  CliRun run = run_fracture(with_folder, dir + "/cube.obj");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(run.err, "");
  const json g = glb_json(read_text(dir + "/cube.glb"));
  EXPECT_EQ(g["materials"][0]["name"], "brick");
  EXPECT_DOUBLE_EQ(g["materials"][0]["pbrMetallicRoughness"]["baseColorFactor"][1].get<double>(), 0.25);
  // Without it the .mtl is looked for in the working directory, and the warning
  // names standard input once.
  CliRun without = run_fracture(args, dir + "/cube.obj");
  ASSERT_EQ(without.exit_code, 0) << without.err;
  EXPECT_EQ(without.err.rfind("fracture: warning: <stdin>: ", 0), 0u) << without.err;
  EXPECT_EQ(without.err.find("<stdin>: <stdin>"), std::string::npos) << without.err;
}

struct BadInput {
  std::string name;
  std::vector<std::string> args;  // {IN} and {OUT} are replaced
  std::string file_text;          // written to {IN} when not empty
  std::string file_name;
  std::string message;            // the whole stderr line, with {IN} replaced
};

void PrintTo(const BadInput& c, std::ostream* os) { *os << c.name; }

class FractureCliErrors : public ::testing::TestWithParam<BadInput> {};

TEST_P(FractureCliErrors, OneLineExitCodeTwoNoOutput) {
  const BadInput& c = GetParam();
  const std::string dir = test_output_dir("FractureCliErrors." + c.name);
  const std::string in = dir + "/" + (c.file_name.empty() ? "in.obj" : c.file_name), out = dir + "/out.glb";
  if (!c.file_text.empty()) write_text(in, c.file_text);
  auto fill = [&](std::string s) {
    for (auto [key, value] : {std::pair{std::string("{IN}"), in}, std::pair{std::string("{OUT}"), out}})
      for (std::size_t at; (at = s.find(key)) != std::string::npos;) s.replace(at, key.size(), value);
    return s;
  };
  std::vector<std::string> args;
  for (const std::string& a : c.args) args.push_back(fill(a));
  CliRun run = run_fracture(args);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.err, fill(c.message) + "\n");
  EXPECT_FALSE(file_exists(out));
  for (const std::string& name : list_dir(dir)) EXPECT_TRUE(name == "in.obj" || name == c.file_name) << name;
}

const std::string kCubeObj = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
                             "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 3 4 8 7\nf 1 5 8 4\nf 2 3 7 6\n";

INSTANTIATE_TEST_SUITE_P(
    Messages, FractureCliErrors,
    ::testing::Values(
        BadInput{"NoInput", {"-o", "{OUT}"}, "", "", "fracture: no input file given (see fracture --help)"},
        BadInput{"NoOutput", {"{IN}", "--plane", "0,0,1,0"}, kCubeObj, "", "fracture: no output given: use -o OUTPUT.glb"},
        BadInput{"MissingFile", {"{IN}", "-o", "{OUT}"}, "", "missing.obj", "fracture: {IN}: cannot open: No such file or directory"},
        BadInput{"ZeroPlane", {"{IN}", "-o", "{OUT}", "--plane", "0,0,0,1"}, kCubeObj, "",
                 "fracture: --plane 0,0,0,1: A, B and C are all zero, so it is not a plane"},
        BadInput{"ShortPlane", {"{IN}", "-o", "{OUT}", "--plane", "0,0,1"}, kCubeObj, "",
                 "fracture: --plane: expected 4 comma-separated numbers, got '0,0,1'"},
        BadInput{"NotANumber", {"{IN}", "-o", "{OUT}", "--plane", "0,0,1,x"}, kCubeObj, "",
                 "fracture: --plane: 'x' is not a finite number"},
        BadInput{"UnknownOption", {"{IN}", "-o", "{OUT}", "--planes", "0,0,1,0"}, kCubeObj, "",
                 "fracture: unknown option --planes (see fracture --help)"},
        BadInput{"BadOutputName", {"{IN}", "-o", "{IN}.png"}, kCubeObj, "",
                 "fracture: -o {IN}.png: the output must end in .glb or .gltf (or be '-')"},
        BadInput{"NoFaces", {"{IN}", "-o", "{OUT}"}, "v 0 0 0\nv 1 0 0\nv 0 1 0\n", "", "fracture: {IN}: the mesh has no faces"},
        BadInput{"NonFinite", {"{IN}", "-o", "{OUT}"}, "v 0 0 0\nv 1 0 nan\nv 0 1 0\nf 1 2 3\n", "",
                 "fracture: {IN}: vertex 1 has a non-finite coordinate (NaN or Inf)"},
        BadInput{"MissingDirectory", {"{IN}", "-o", "{IN}.d/sub/out.glb"}, kCubeObj, "",
                 "fracture: {IN}.d/sub/out.glb: cannot write: directory {IN}.d/sub does not exist"},
        BadInput{"BadReportDirectory", {"{IN}", "-o", "{OUT}", "--report", "{IN}.d/r.json"}, kCubeObj, "",
                 "fracture: {IN}.d/r.json: cannot write: directory {IN}.d does not exist"},
        BadInput{"ReportIsTheOutput", {"{IN}", "-o", "{OUT}", "--report", "{OUT}", "--plane", "1,0,0,-0.5"}, kCubeObj,
                 "", "fracture: --report {OUT}: the same file as -o {OUT}"},
        BadInput{"OutputIsTheInput", {"{IN}", "-o", "{IN}", "--plane", "1,0,0,-0.5"}, "not read", "in.glb",
                 "fracture: -o {IN}: the same file as INPUT {IN}"},
        BadInput{"NegativeDensity", {"{IN}", "-o", "{OUT}", "--density", "-1"}, kCubeObj, "",
                 "fracture: --density: must be greater than 0, got -1"},
        BadInput{"TooManyParts",
                 {"{IN}", "-o", "{OUT}", "--plane", "1,0,0,-0.5", "--plane", "0,1,0,-0.5", "--max-parts", "3"},
                 kCubeObj, "", "fracture: {IN}: plane 2 makes 4 parts, more than the limit of 3 (--max-parts)"},
        BadInput{"ZeroMaxParts", {"{IN}", "-o", "{OUT}", "--max-parts", "0"}, kCubeObj, "",
                 "fracture: --max-parts: must be at least 1"}),
    [](const auto& info) { return info.param.name; });

TEST(FractureCli, UnknownFormatIsAnInputError) {
  const std::string dir = test_output_dir("FractureCli.UnknownFormat");
  write_text(dir + "/mesh.xyz", "hello\n");
  CliRun run = run_fracture({dir + "/mesh.xyz", "-o", dir + "/out.glb"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.err.rfind("fracture: " + dir + "/mesh.xyz: unknown mesh format", 0), 0u) << run.err;
  EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1);
  EXPECT_FALSE(file_exists(dir + "/out.glb"));
}

TEST(FractureCli, OpenMeshIsCutWithAWarning) {
  const std::string dir = test_output_dir("FractureCli.OpenMesh");
  Mesh box = cube_mesh({0, 0, 0}, {1, 1, 1});
  box.triangles.resize(10);  // drop one side
  write_text(dir + "/open.off", off_text(box));
  CliRun run = run_fracture({dir + "/open.off", "-o", dir + "/out.glb", "--report", dir + "/r.json", "--plane", "0,0,1,-0.5"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.err.find("warning"), std::string::npos);
  EXPECT_NE(run.err.find("not closed"), std::string::npos);
  json r = json::parse(read_text(dir + "/r.json"));
  EXPECT_EQ(r["mesh"]["closed"], false);
  EXPECT_EQ(r["mesh"]["open_boundary_edges"], 4);
  EXPECT_TRUE(PassesGltfValidator(dir + "/out.glb"));
}

}  // namespace
}  // namespace shardkit::test
