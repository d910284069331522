// fracture's patterns from the command line: Voronoi cells, points files, impacts,
// slices, levels; their messages, limits and outputs.
#include <cmath>
#include <map>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_runner.h"
#include "gltf_validator.h"
#include "invariants.h"
#include "shardkit/io/read_parts.h"

namespace shardkit::test {
namespace {

using json = nlohmann::json;

const std::string kRing = std::string(SHARDKIT_EXAMPLES_DIR) + "/data/ring.obj";

PartsScene read_scene(const std::string& glb) {
  Result<PartsScene> scene = io::read_parts_scene(glb);
  EXPECT_TRUE(scene.ok()) << (scene.ok() ? "" : scene.error().message);
  return scene.ok() ? std::move(*scene) : PartsScene{};
}

// Usage errors: exit 2, exactly this one line, no output file.
void expect_usage_error(const std::vector<std::string>& args, const std::string& message, const std::string& glb) {
  CliRun run = run_fracture(args);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.err, "fracture: " + message + "\n");
  EXPECT_FALSE(file_exists(glb));
}

TEST(FracturePatternsCli, VoronoiPartsValidateAndListSymmetricNeighbours) {
  const std::string dir = test_output_dir("FracturePatternsCli.Voronoi");
  const std::string glb = dir + "/ring.glb", report = dir + "/ring.json";
  CliRun run = run_fracture({kRing, "-o", glb, "--voronoi", "16", "--seed", "2", "--report", report, "-q"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_TRUE(PassesGltfValidator(glb));
  const json r = json::parse(read_text(report));
  EXPECT_LE(r["volume_error"].get<double>(), 1e-9);
  EXPECT_EQ(r["seeds"]["used"], 16);
  const PartsScene scene = read_scene(glb);
  ASSERT_GE(scene.parts.size(), 16u);
  std::map<std::pair<int, int>, double> areas;
  for (std::size_t p = 0; p < scene.parts.size(); ++p) {
    EXPECT_TRUE(scene.parts[p].closed);
    EXPECT_TRUE(IsClosedOriented(scene.parts[p].mesh)) << scene.parts[p].name;
    for (const Part::Neighbour& n : scene.parts[p].neighbours) areas[{static_cast<int>(p), n.part}] = n.area;
  }
  ASSERT_FALSE(areas.empty());
  for (const auto& [pq, area] : areas) EXPECT_EQ(areas.at({pq.second, pq.first}), area);
}

TEST(FracturePatternsCli, PointsFileCountsOutsideAndRepeatedSeeds) {
  const std::string dir = test_output_dir("FracturePatternsCli.Points");
  const std::string glb = dir + "/ring.glb", report = dir + "/ring.json", points = dir + "/seeds.txt";
  write_text(points, "# ring seeds\n1 0 0\n-1, 0.1, 0   # commas are fine\n\n1 0 0\n0 1 0.05\n0 0 0\n9 9 9\n");
  CliRun run = run_fracture({kRing, "-o", glb, "--points", points, "--report", report});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.err.find("fracture: warning: " + kRing + ": 1 repeated seed points were dropped\n"), std::string::npos)
      << run.err;
  EXPECT_NE(run.err.find(kRing + ": 2 seed points lie outside the mesh"), std::string::npos) << run.err;
  const json r = json::parse(read_text(report));
  EXPECT_EQ(r["seeds"]["used"], 5);
  EXPECT_EQ(r["seeds"]["duplicates_dropped"], 1);
  EXPECT_EQ(r["seeds"]["outside_mesh"], 2);  // the origin is in the ring's hole
  EXPECT_TRUE(PassesGltfValidator(glb));
  // The file is recorded by name and hash, never by path.
  EXPECT_EQ(read_text(glb).find(dir), std::string::npos);
  EXPECT_NE(read_text(glb).find("seeds.txt"), std::string::npos);
}

TEST(FracturePatternsCli, PlyPointCloudGivesTheSeeds) {
  const std::string dir = test_output_dir("FracturePatternsCli.Ply");
  const std::string glb = dir + "/ring.glb", points = dir + "/seeds.ply", report = dir + "/r.json";
  write_text(points, "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                     "end_header\n0.4 0 0\n-0.4 0 0\n0 0.4 0\n");
  CliRun run = run_fracture({kRing, "-o", glb, "--points", points, "--report", report, "-q"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(json::parse(read_text(report))["seeds"]["used"], 3);
}

TEST(FracturePatternsCli, BadPointsFilesNameTheirLineAndColumn) {
  const std::string dir = test_output_dir("FracturePatternsCli.BadPoints");
  const std::string glb = dir + "/out.glb", points = dir + "/p.txt";
  write_text(points, "1 2 3\n# fine\n4 5 x6\n");
  expect_usage_error({kRing, "-o", glb, "--points", points}, points + ":3:5: expected a number", glb);
  write_text(points, "1 2\n");
  expect_usage_error({kRing, "-o", glb, "--points", points}, points + ":1:4: expected three numbers (x y z)", glb);
  write_text(points, "1 2 3 4\n");
  expect_usage_error({kRing, "-o", glb, "--points", points}, points + ":1:7: more than three numbers on a line", glb);
  write_text(points, "1 2 1e400\n");
  expect_usage_error({kRing, "-o", glb, "--points", points}, points + ":1:5: a number beyond the double range", glb);
  write_text(points, "1 2 1e300\n");
  expect_usage_error({kRing, "-o", glb, "--points", points}, points + ":1:1: the point has a coordinate beyond 1e18", glb);
  const std::string ply = dir + "/p.ply";
  write_text(ply, "ply\nformat ascii 1.0\nelement vertex 2\nproperty double x\nproperty double y\nproperty double z\n"
                  "end_header\n0 0 0\n1e300 0 0\n");
  expect_usage_error({kRing, "-o", glb, "--points", ply}, ply + ": vertex 1 has a coordinate beyond 1e18", glb);
  write_text(points, "# nothing\n\n");
  expect_usage_error({kRing, "-o", glb, "--points", points}, points + ": no seed points (want lines of \"x y z\")", glb);
  expect_usage_error({kRing, "-o", glb, "--points", dir + "/missing.txt"},
                     dir + "/missing.txt: cannot open: No such file or directory", glb);
}

TEST(FracturePatternsCli, OptionsThatNeedEachOther) {
  const std::string dir = test_output_dir("FracturePatternsCli.Options");
  const std::string glb = dir + "/out.glb";
  expect_usage_error({kRing, "-o", glb, "--jitter", "5,0.1"}, "--jitter needs --slices", glb);
  expect_usage_error({kRing, "-o", glb, "--voronoi", "5", "--impact", "0,0,0"}, "--impact needs --radius", glb);
  expect_usage_error({kRing, "-o", glb, "--voronoi", "5", "--radius", "1"}, "--radius needs --impact", glb);
  expect_usage_error({kRing, "-o", glb, "--impact", "0,0,0", "--radius", "1"}, "--impact needs --voronoi N", glb);
  expect_usage_error({kRing, "-o", glb, "--voronoi", "5", "--plane", "1,0,0,0"},
                     "give one pattern: --plane, --voronoi, --points or --slices (see fracture --help)", glb);
  expect_usage_error({kRing, "-o", glb, "--voronoi", "0"}, "--voronoi: must be at least 1", glb);
  expect_usage_error({kRing, "-o", glb, "--slices", "2,0,1"},
                     "--slices 2,0,1: each count must be a whole number from 1 to 10000", glb);
  expect_usage_error({kRing, "-o", glb, "--slices", "2,2,2", "--jitter", "95,0"},
                     "--jitter 95,0: the angle must be in [0, 90) degrees", glb);
  expect_usage_error({kRing, "-o", glb, "--voronoi", "5", "--levels", "1", "--level-counts", "3"},
                     "--levels must be at least 2 (level 1 is the pattern itself)", glb);
  expect_usage_error({kRing, "-o", glb, "--voronoi", "5", "--levels", "3", "--level-counts", "3"},
                     "--levels 3 needs 2 or 3 --level-counts, not 1", glb);
}

TEST(FracturePatternsCli, MaxPartsRefusesBeforeTheWork) {
  const std::string dir = test_output_dir("FracturePatternsCli.MaxParts");
  const std::string glb = dir + "/out.glb";
  expect_usage_error({kRing, "-o", glb, "--voronoi", "5000", "--max-parts", "100"},
                     kRing + ": 5000 seeds make at least as many parts, more than the limit of 100 (--max-parts)", glb);
  expect_usage_error({kRing, "-o", glb, "--voronoi", "20", "--levels", "3", "--level-counts", "10,10", "--max-parts",
                      "1000"},
                     kRing + ": 3 levels make at least 2000 parts, more than the limit of 1000 (--max-parts)", glb);
}

TEST(FracturePatternsCli, SlicesMakeBricks) {
  const std::string dir = test_output_dir("FracturePatternsCli.Slices");
  const std::string glb = dir + "/ring.glb", report = dir + "/ring.json";
  CliRun run = run_fracture({kRing, "-o", glb, "--slices", "4,1,2", "--jitter", "3,0.1", "--report", report, "-q"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_TRUE(PassesGltfValidator(glb));
  const json r = json::parse(read_text(report));
  EXPECT_EQ(r["planes"].size(), 4u);
  EXPECT_LE(r["volume_error"].get<double>(), 1e-9);
}

// A two-level hierarchy: validates, nests each leaf under its parent in Blender,
// and every parent's leaves fill exactly its volume, inside its box.
TEST(FracturePatternsCli, TwoLevelsNestLeavesUnderTheirParents) {
  const std::string dir = test_output_dir("FracturePatternsCli.Levels");
  const std::string glb = dir + "/ring.glb";
  CliRun run = run_fracture({kRing, "-o", glb, "--levels", "2", "--level-counts", "6,3", "-q"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_TRUE(PassesGltfValidator(glb));
  const PartsScene scene = read_scene(glb);
  std::vector<double> held(scene.parts.size(), 0);
  std::size_t leaves = 0;
  for (const Part& p : scene.parts) {
    if (p.parent < 0) {
      EXPECT_EQ(p.level, 1);
      EXPECT_TRUE(p.mesh.triangles.empty()) << p.name;
      continue;
    }
    ++leaves;
    EXPECT_EQ(p.level, 2);
    const Part& parent = scene.parts[p.parent];
    held[p.parent] += p.volume;
    EXPECT_FALSE(p.mesh.triangles.empty());
    for (int k = 0; k < 3; ++k) {
      EXPECT_GE(p.bbox_min[k], parent.bbox_min[k] - 1e-12) << p.name;
      EXPECT_LE(p.bbox_max[k], parent.bbox_max[k] + 1e-12) << p.name;
    }
  }
  EXPECT_GE(leaves, 18u);
  for (std::size_t i = 0; i < scene.parts.size(); ++i)
    if (scene.parts[i].parent < 0) {
      EXPECT_NEAR(held[i], scene.parts[i].volume, 1e-9 * scene.parts[i].volume);
    }
  CliRun blender = run_tool("blender", {"-b", "--factory-startup", "--python", SHARDKIT_BLENDER_HIERARCHY, "--", glb});
  ASSERT_NE(blender.exit_code, 127) << "blender is not installed: run `make test`, which installs it";
  EXPECT_EQ(blender.exit_code, 0) << blender.out << blender.err;
  EXPECT_NE(blender.out.find("(" + std::to_string(leaves) + " leaves with meshes), 0 mismatches"), std::string::npos)
      << blender.out;
  // simulate moves the leaves.
  const std::string moved = dir + "/moved.glb", track = dir + "/track.csv";
  run = run_simulate({glb, std::string(SHARDKIT_EXAMPLES_DIR) + "/scripts/falling_pile.txt", "-o", moved, "--track", track,
                      "-q"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(read_scene(moved).parts.size(), leaves);
}

}  // namespace
}  // namespace shardkit::test
