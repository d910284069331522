// examples/Makefile: the shot's assets and frames as Make targets. make -j builds them,
// only stale outputs are rebuilt (touching the level file rebuilds its chain, never
// the terrain), and a build into another folder gives the same bytes.
#include <gtest/gtest.h>

#include <chrono>
#include <cstring>
#include <filesystem>

#include "cli_runner.h"
#include "gltf_validator.h"
#include "shardkit/io/exr.h"
#include "shardkit/io/read_model.h"

namespace shardkit::test {
namespace {

namespace fs = std::filesystem;
const std::string kExamples = SHARDKIT_EXAMPLES_DIR;

CliRun make(const std::string& out, const std::string& levels, std::vector<std::string> extra = {}) {
  // Small frames: this is about what Make rebuilds, and the sanitizer build runs it too.
  std::vector<std::string> args{"-C", kExamples, "-j2", "OUT=" + out, "LEVELS=" + levels, "SIZE=160x90",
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

// Why two files that should be the same bytes are not: for two EXRs whose pixels are
// the same, that only their deflate streams differ. igzip has been seen to choose other
// (valid) matches for the same block under heavy load (docs/design.md, determinism), and
// this tells that case from a real difference in what was rendered.
std::string why_they_differ(const std::string& name, const std::string& a, const std::string& b) {
  if (!name.ends_with(".exr")) return "";
  const Result<FrameImage> x = io::decode_exr({a.begin(), a.end()}, name), y = io::decode_exr({b.begin(), b.end()}, name);
  if (!x.ok() || !y.ok()) return " (one of them does not decode)";
  bool same_pixels = x->id == y->id;  // the float arrays bit for bit (NaN, -0), from the one table
  for (const FloatChannelGroup& g : kFloatChannelGroups) {
    const std::vector<float>& u = x.value().*g.array;
    const std::vector<float>& v = y.value().*g.array;
    same_pixels = same_pixels && u.size() == v.size() && std::memcmp(u.data(), v.data(), u.size() * sizeof(float)) == 0;
  }
  return same_pixels ? " (the pixels are the same: only the deflate streams differ)" : " (the pixels differ)";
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
    if (!message.empty()) {
      EXPECT_EQ(run.err, message);
    }
  }
  EXPECT_FALSE(file_exists(dir + "/x.glb"));
  EXPECT_EQ(run_tool(exe, {"--help"}).exit_code, 0);
  EXPECT_NE(run_tool(exe, {"--version"}).out.find("make_terrain"), std::string::npos);
}

// level_to_shot behaves as the tools do: a bad line is FILE:LINE:COL and exit 2, a
// level that is not there is named, and nothing is written then; the same level and
// seed give the same bytes.
TEST(LevelToShot, WritesTheShotsInputsOrOneLineAndExitTwo) {
  const std::string dir = test_output_dir("LevelToShot");
  const std::string exe = SHARDKIT_LEVEL_TO_SHOT_EXE;
  fs::create_directories(dir + "/a");
  fs::create_directories(dir + "/b");
  for (const char* out : {"a", "b"})
    ASSERT_EQ(run_tool(exe, {kExamples + "/shot/levels.txt", "-o", dir + "/" + out, "--seed", "3", "-q"}).exit_code, 0);
  for (const char* f : {"fleet.glb", "seeds.txt", "shot.txt"})
    EXPECT_TRUE(read_text(dir + "/a/" + f) == read_text(dir + "/b/" + f)) << f;
  EXPECT_TRUE(PassesGltfValidator(dir + "/a/fleet.glb"));
  write_text(dir + "/bad.txt", "level\n  fighter 1, 2, x, 0, 0, 1, none\nend\n");
  fs::create_directories(dir + "/c");
  const std::pair<std::vector<std::string>, std::string> bad[] = {
      {{dir + "/bad.txt", "-o", dir + "/c"}, "level_to_shot: " + dir + "/bad.txt:2:17: expected a number, got 'x'\n"},
      {{kExamples + "/shot/levels.txt", "-o", dir + "/c", "--level", "9"},
       "level_to_shot: " + kExamples + "/shot/levels.txt: level 9 does not exist: the file has 2\n"},
      {{kExamples + "/shot/levels.txt"}, "level_to_shot: no output folder given: use -o DIR\n"},
      {{kExamples + "/shot/levels.txt", "-o", dir + "/c", "--scroll", "-1"}, ""},
  };
  for (const auto& [args, message] : bad) {
    CliRun run = run_tool(exe, args);
    EXPECT_EQ(run.exit_code, 2) << run.err;
    if (!message.empty()) {
      EXPECT_EQ(run.err, message);
    }
  }
  EXPECT_TRUE(fs::is_empty(dir + "/c")) << "nothing written after an error";
  EXPECT_EQ(run_tool(exe, {"--help"}).exit_code, 0);
}

// A CSV file's rows after its header, split at commas.
std::vector<std::vector<std::string>> csv_rows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::size_t at = text.find('\n') + 1;
  while (at < text.size()) {
    std::size_t end = text.find('\n', at);
    if (end == std::string::npos) end = text.size();
    std::vector<std::string> fields;
    for (std::size_t p = at; p <= end;) {
      const std::size_t comma = std::min(text.find(',', p), end);
      fields.push_back(text.substr(p, comma - p));
      p = comma + 1;
    }
    rows.push_back(std::move(fields));
    at = end + 1;
  }
  return rows;
}

Vec3 vec_at(const std::vector<std::string>& row, std::size_t first) {
  return {std::stod(row[first]), std::stod(row[first + 1]), std::stod(row[first + 2])};
}

// Where the script says each ship waits: its "# TYPE (level line N): waits at (x, y, z)".
std::vector<Vec3> ship_starts(const std::string& script) {
  std::vector<Vec3> out;
  for (std::size_t at = script.find("waits at ("); at != std::string::npos; at = script.find("waits at (", at + 1)) {
    Vec3 p;
    std::sscanf(script.c_str() + at, "waits at (%lf, %lf, %lf)", &p.x, &p.y, &p.z);
    out.push_back(p);
  }
  return out;
}

// The shot from a level file: each ship 20 to 40 pieces, every piece ending above the
// terrain under it; smoke only from pieces that broke loose and fly (none while the
// ships fly whole, each puff born at a moving piece).
void check_shot(const std::string& dir) {
  const std::vector<Vec3> starts = ship_starts(read_text(dir + "/shot.txt"));
  ASSERT_EQ(starts.size(), 3u);
  const auto track = csv_rows(read_text(dir + "/shot_track.csv"));
  std::map<int, std::map<std::string, Vec3>> at;  // frame -> piece -> centre
  for (const auto& row : track) at[std::stoi(row[0])][row[2]] = vec_at(row, 3);
  ASSERT_EQ(at.size(), 150u);
  std::vector<int> per_ship(starts.size(), 0);
  for (const auto& [piece, p] : at[0]) {
    std::size_t nearest = 0;
    for (std::size_t k = 1; k < starts.size(); ++k)
      if (length(starts[k] - p) < length(starts[nearest] - p)) nearest = k;
    ++per_ship[nearest];
  }
  for (std::size_t k = 0; k < starts.size(); ++k) {
    EXPECT_GE(per_ship[k], 20) << "ship " << k;
    EXPECT_LE(per_ship[k], 40) << "ship " << k;
  }
  Result<Model> terrain = io::read_model(dir + "/terrain.glb");
  ASSERT_TRUE(terrain.ok()) << terrain.error().message;
  for (const auto& [piece, p] : at[149]) {
    const double ground = height_under(terrain->mesh, p.x, p.z);
    ASSERT_FALSE(std::isnan(ground)) << piece;
    EXPECT_GT(p.y, ground) << piece << " ended below the terrain";
  }
  // The smoke, from the same run with its particles written out.
  CliRun smoke = run_tool(SHARDKIT_SIMULATE_EXE, {dir + "/parts.glb", dir + "/shot.txt", "-o", dir + "/../smoke.glb",
                                                  "--particle-track", dir + "/../smoke.csv", "-q"});
  ASSERT_EQ(smoke.exit_code, 0) << smoke.err;
  const auto puffs = csv_rows(read_text(dir + "/../smoke.csv"));
  std::size_t born = 0;
  for (const auto& row : puffs) {
    const int frame = std::stoi(row[0]);
    EXPECT_GE(std::stod(row[1]), 1.5) << "smoke before the first hit, while every ship flies whole";
    if (frame == 0 || std::stod(row[10]) >= 1.0 / 30) continue;  // born before this frame's steps
    ++born;
    // Born on a piece's surface (within a boss piece's reach of its centre) that
    // flies: faster than 1 unit a second over the frame (the source asks for 2 at
    // the step it emits).
    bool at_a_flying_piece = false;
    for (const auto& [piece, p] : at[frame])
      if (length(p - vec_at(row, 4)) < 1.5 && length(p - at[frame - 1][piece]) * 30 > 1.0) at_a_flying_piece = true;
    EXPECT_TRUE(at_a_flying_piece) << "a puff born away from every flying piece, frame " << frame << ", id " << row[3];
  }
  EXPECT_GT(born, 1000u);
}

TEST(ExamplesMake, BuildsTheShotRebuildsOnlyWhatIsStaleAndAnotherFolderGetsTheSameBytes) {
  const std::string dir = test_output_dir("ExamplesMake");
  // The level file is copied so that touching it leaves the repository alone.
  fs::create_directories(dir + "/src");
  fs::copy_file(kExamples + "/shot/levels.txt", dir + "/src/levels.txt");
  const std::string levels = dir + "/src/levels.txt";
  CliRun first = make(dir + "/a", levels);
  ASSERT_EQ(first.exit_code, 0) << first.out << first.err;
  for (const char* f : {"terrain.glb", "fleet.glb", "seeds.txt", "shot.txt", "parts.glb", "shot.glb",
                        "contact_sheet.png", "frames/0000.exr", "frames/0147.exr", "frames/0075.png"})
    EXPECT_TRUE(file_exists(dir + "/a/" + f)) << f;
  for (const char* f : {"fleet.glb", "parts.glb", "shot.glb"}) EXPECT_TRUE(PassesGltfValidator(dir + "/a/" + f)) << f;
  check_shot(dir + "/a");
  // Blender imports the shot with its terrain (the three boards, one scenery file, one
  // node) and plays it as the track says.
  CliRun blender = run_tool("blender", {"-b", "--factory-startup", "--python", SHARDKIT_BLENDER_CHECK, "--",
                                        dir + "/a/shot.glb", dir + "/a/shot_track.csv", "30", "0", "75", "149"});
  ASSERT_NE(blender.exit_code, 127) << "blender is not installed: run `make test`, which installs it";
  EXPECT_EQ(blender.exit_code, 0) << blender.out << blender.err;
  EXPECT_NE(blender.out.find("scenery scenery_0_terrain: 12675 vertices"), std::string::npos) << blender.out;
  EXPECT_NE(blender.out.find(" 0 mismatches"), std::string::npos) << blender.out;

  CliRun nothing = make(dir + "/a", levels, {"-n"});
  EXPECT_EQ(nothing.out.find("cli/"), std::string::npos) << "up to date: no tool runs\n" << nothing.out;

  const auto terrain_time = fs::last_write_time(dir + "/a/terrain.glb");
  const auto parts_time = fs::last_write_time(dir + "/a/parts.glb");
  fs::last_write_time(levels, fs::file_time_type::clock::now() + std::chrono::seconds(5));
  CliRun planned = make(dir + "/a", levels, {"-n"});
  for (const char* tool : {"level_to_shot", "cli/fracture", "cli/simulate", "cli/render"})
    EXPECT_NE(planned.out.find(tool), std::string::npos) << tool << "\n" << planned.out;
  EXPECT_EQ(planned.out.find("make_terrain"), std::string::npos) << "the terrain is not stale\n" << planned.out;
  CliRun again = make(dir + "/a", levels);
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(fs::last_write_time(dir + "/a/terrain.glb"), terrain_time);
  EXPECT_NE(fs::last_write_time(dir + "/a/parts.glb"), parts_time);

  CliRun elsewhere = make(dir + "/b", levels);
  ASSERT_EQ(elsewhere.exit_code, 0) << elsewhere.err;
  const auto a = files_under(dir + "/a"), b = files_under(dir + "/b");
  ASSERT_EQ(a.size(), b.size());
  EXPECT_GT(a.size(), 100u);
  for (const auto& [name, bytes] : a) {
    ASSERT_TRUE(b.count(name)) << name;
    EXPECT_TRUE(b.at(name) == bytes) << name << " differs between the two folders"
                                     << why_they_differ(name, bytes, b.at(name));
  }
}

}  // namespace
}  // namespace shardkit::test
