// examples/Makefile: the shot's assets and frames as Make targets. make -j builds them,
// only stale outputs are rebuilt (touching the mesh rebuilds its chain, never the
// terrain), and a build into another folder gives the same bytes.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>

#include "cli_runner.h"
#include "gltf_validator.h"
#include "shardkit/io/read_model.h"

namespace shardkit::test {
namespace {

namespace fs = std::filesystem;
const std::string kExamples = SHARDKIT_EXAMPLES_DIR;

CliRun make(const std::string& out, const std::string& mesh, std::vector<std::string> extra = {}) {
  // Small frames: this is about what Make rebuilds, and the sanitizer build runs it too.
  std::vector<std::string> args{"-C", kExamples, "-j2", "OUT=" + out, "MESH=" + mesh, "SIZE=160x90",
                                std::string("BUILD=") + SHARDKIT_BUILD_DIR};
  args.insert(args.end(), extra.begin(), extra.end());
  return run_tool("make", args);
}

// The terrain's height under (x, z): the triangle whose top view holds the point,
// interpolated; NaN off the strip.
double height_under(const Mesh& m, double x, double z) {
  for (const auto& t : m.triangles) {
    const Vec3 a = m.positions[t[0]], b = m.positions[t[1]], c = m.positions[t[2]];
    const double d = (b.z - c.z) * (a.x - c.x) + (c.x - b.x) * (a.z - c.z);
    if (d == 0) continue;
    const double u = ((b.z - c.z) * (x - c.x) + (c.x - b.x) * (z - c.z)) / d;
    const double v = ((c.z - a.z) * (x - c.x) + (a.x - c.x) * (z - c.z)) / d;
    if (u >= -1e-12 && v >= -1e-12 && u + v <= 1 + 1e-12) return u * a.y + v * b.y + (1 - u - v) * c.y;
  }
  return std::nan("");
}

// Every file under dir (relative names, sorted), with its bytes.
std::map<std::string, std::string> files_under(const std::string& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) out[fs::relative(e.path(), dir).string()] = read_text(e.path().string());
  return out;
}

// make_terrain behaves as the tools do: the same seed gives the same bytes, a bad
// request is one line and exit 2, and it writes nothing then.
TEST(MakeTerrain, SameSeedSameBytesAndBadRequestsExitTwo) {
  const std::string dir = test_output_dir("MakeTerrain");
  const std::string exe = SHARDKIT_MAKE_TERRAIN_EXE;
  for (const char* name : {"a", "b"})
    ASSERT_EQ(run_tool(exe, {"-o", dir + "/" + name + ".glb", "--seed", "5", "-q"}).exit_code, 0);
  ASSERT_EQ(run_tool(exe, {"-o", dir + "/c.glb", "--seed", "6", "-q"}).exit_code, 0);
  EXPECT_TRUE(read_text(dir + "/a.glb") == read_text(dir + "/b.glb"));
  EXPECT_FALSE(read_text(dir + "/a.glb") == read_text(dir + "/c.glb"));
  EXPECT_TRUE(PassesGltfValidator(dir + "/a.glb"));
  const std::pair<std::vector<std::string>, std::string> bad[] = {
      {{"--seed", "5"}, "make_terrain: no output given: use -o terrain.glb\n"},
      {{"-o", dir + "/x.glb", "--points", "2"}, "make_terrain: terrain: points must be 3 to 4097 a side\n"},
      {{"-o", dir + "/x.glb", "--wobble", "1"}, "make_terrain: unknown option --wobble (see make_terrain --help)\n"},
      {{"-o", dir + "/x.glb", "--origin", "1,2"}, ""},
  };
  for (const auto& [args, message] : bad) {
    CliRun run = run_tool(exe, args);
    EXPECT_EQ(run.exit_code, 2) << run.err;
    if (!message.empty()) EXPECT_EQ(run.err, message);
  }
  EXPECT_FALSE(file_exists(dir + "/x.glb"));
  EXPECT_EQ(run_tool(exe, {"--help"}).exit_code, 0);
  EXPECT_NE(run_tool(exe, {"--version"}).out.find("make_terrain"), std::string::npos);
}

TEST(ExamplesMake, BuildsTheShotRebuildsOnlyWhatIsStaleAndAnotherFolderGetsTheSameBytes) {
  const std::string dir = test_output_dir("ExamplesMake");
  // The mesh is copied so that touching it leaves the repository alone.
  fs::create_directories(dir + "/src");
  for (const char* f : {"ring.obj", "ring.mtl", "ring_checker.png"})
    fs::copy_file(kExamples + "/data/" + f, dir + "/src/" + f);
  const std::string mesh = dir + "/src/ring.obj";
  CliRun first = make(dir + "/a", mesh);
  ASSERT_EQ(first.exit_code, 0) << first.out << first.err;
  for (const char* f : {"terrain.glb", "parts.glb", "shot.glb", "contact_sheet.png", "frames/0000.exr", "frames/0087.exr",
                        "frames/0045.png"})
    EXPECT_TRUE(file_exists(dir + "/a/" + f)) << f;
  EXPECT_TRUE(PassesGltfValidator(dir + "/a/shot.glb"));
  // The shot's pieces end above the terrain (each centre over the ground under it).
  Result<Model> terrain = io::read_model(dir + "/a/terrain.glb");
  ASSERT_TRUE(terrain.ok()) << terrain.error().message;
  const std::string track = read_text(dir + "/a/shot_track.csv");
  int last_frame_pieces = 0;
  for (std::size_t at = track.find('\n') + 1; at < track.size();) {
    const std::size_t end = track.find('\n', at);
    const std::string row = track.substr(at, end - at);
    at = end == std::string::npos ? track.size() : end + 1;
    if (row.rfind("89,", 0) != 0) continue;  // frame 89, the last
    std::vector<double> v;
    std::size_t p = 0;
    for (int field = 0; field < 6; ++field) {
      const std::size_t comma = row.find(',', p);
      if (field >= 3) v.push_back(std::stod(row.substr(p, comma - p)));
      p = comma + 1;
    }
    const double ground = height_under(terrain->mesh, v[0], v[2]);
    ASSERT_FALSE(std::isnan(ground)) << row;
    EXPECT_GT(v[1], ground) << "a piece ended below the terrain: " << row;
    ++last_frame_pieces;
  }
  EXPECT_GT(last_frame_pieces, 20);
  // Blender imports the shot with its terrain (the three boards, one scenery file, one
  // node) and plays it as the track says.
  CliRun blender = run_tool("blender", {"-b", "--factory-startup", "--python", SHARDKIT_BLENDER_CHECK, "--",
                                        dir + "/a/shot.glb", dir + "/a/shot_track.csv", "30", "0", "45", "89"});
  ASSERT_NE(blender.exit_code, 127) << "blender is not installed: run `make test`, which installs it";
  EXPECT_EQ(blender.exit_code, 0) << blender.out << blender.err;
  EXPECT_NE(blender.out.find("scenery scenery_0_terrain: 12675 vertices"), std::string::npos) << blender.out;
  EXPECT_NE(blender.out.find(" 0 mismatches"), std::string::npos) << blender.out;

  CliRun nothing = make(dir + "/a", mesh, {"-n"});
  EXPECT_EQ(nothing.out.find("cli/"), std::string::npos) << "up to date: no tool runs\n" << nothing.out;

  const auto terrain_time = fs::last_write_time(dir + "/a/terrain.glb");
  const auto parts_time = fs::last_write_time(dir + "/a/parts.glb");
  fs::last_write_time(mesh, fs::file_time_type::clock::now() + std::chrono::seconds(5));
  CliRun planned = make(dir + "/a", mesh, {"-n"});
  EXPECT_NE(planned.out.find("cli/fracture"), std::string::npos) << planned.out;
  EXPECT_NE(planned.out.find("cli/simulate"), std::string::npos) << planned.out;
  EXPECT_NE(planned.out.find("cli/render"), std::string::npos) << planned.out;
  EXPECT_EQ(planned.out.find("make_terrain"), std::string::npos) << "the terrain is not stale\n" << planned.out;
  CliRun again = make(dir + "/a", mesh);
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(fs::last_write_time(dir + "/a/terrain.glb"), terrain_time);
  EXPECT_NE(fs::last_write_time(dir + "/a/parts.glb"), parts_time);

  CliRun elsewhere = make(dir + "/b", mesh);
  ASSERT_EQ(elsewhere.exit_code, 0) << elsewhere.err;
  const auto a = files_under(dir + "/a"), b = files_under(dir + "/b");
  ASSERT_EQ(a.size(), b.size());
  EXPECT_GT(a.size(), 60u);
  for (const auto& [name, bytes] : a) {
    ASSERT_TRUE(b.count(name)) << name;
    EXPECT_TRUE(b.at(name) == bytes) << name << " differs between the two folders";
  }
}

}  // namespace
}  // namespace shardkit::test
