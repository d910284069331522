// simulate end to end: fracture's parts in, an animated GLB and tracks out, checked
// by the glTF-Validator and by Blender.
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cmath>
#include <map>
#include <cstdlib>
#include <sstream>
#include <thread>

#include <gtest/gtest.h>

#include "cli_runner.h"
#include "gltf_validator.h"

namespace shardkit::test {
namespace {

const std::string kExamples = SHARDKIT_EXAMPLES_DIR;

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  for (std::string line; std::getline(ss, line);) out.push_back(line);
  return out;
}

TEST(SimulateCli, HelpAndVersion) {
  CliRun help = run_simulate({"--help"});
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("Usage: simulate [PARTS.glb] SCRIPT -o OUT.glb"), std::string::npos);
  EXPECT_NE(help.out.find("130 (SIGINT) and 143 (SIGTERM): stopped"), std::string::npos);
  CliRun version = run_simulate({"--version"});
  EXPECT_EQ(version.exit_code, 0);
  EXPECT_NE(version.out.find("-ffp-contract=off"), std::string::npos);
}

TEST(SimulateCli, FallingPileBakesAValidAnimationAndATrack) {
  const std::string dir = test_output_dir("SimulateCli.FallingPile");
  CliRun run = run_simulate({ring_parts(), kExamples + "/scripts/falling_pile.txt", "-o", dir + "/out.glb", "--track",
                             dir + "/track.csv", "-q"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_TRUE(PassesGltfValidator(dir + "/out.glb"));
  std::vector<std::string> rows = lines(read_text(dir + "/track.csv"));
  ASSERT_FALSE(rows.empty());
  EXPECT_EQ(rows[0], "frame,time,node,tx,ty,tz,qx,qy,qz,qw");
  EXPECT_EQ(rows.size(), 1u + 90u * 8u);  // 3 s at 30 fps, 8 parts
  EXPECT_EQ(rows[1].rfind("0,0,part_000,", 0), 0u);
}

TEST(SimulateCli, ParticlesAloneWithoutParts) {
  const std::string dir = test_output_dir("SimulateCli.ParticlesOnly");
  write_text(dir + "/fountain.txt",
             "fps 24\nframes 12\ngroup spray capacity=500\n  source velocity=Sphere((0,4,0), 1)\n"
             "  Source 300 Point((0,0,0))\n  Gravity (0,-9.81,0)\n  KillOld 0.25\n  Move\nend\n");
  CliRun run = run_simulate({dir + "/fountain.txt", "-o", dir + "/out.glb", "--particle-track", dir + "/p.csv"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_TRUE(PassesGltfValidator(dir + "/out.glb"));
  std::vector<std::string> rows = lines(read_text(dir + "/p.csv"));
  ASSERT_GT(rows.size(), 100u);
  EXPECT_EQ(rows[0], "frame,time,group,id,px,py,pz,vx,vy,vz,age");
}

TEST(SimulateCli, ScriptErrorsPointAtTheLineAndLeaveNoOutput) {
  const std::string dir = test_output_dir("SimulateCli.ScriptError");
  write_text(dir + "/bad.txt", "fps 30\nframes 10\ngroup pieces\n  Gravty (0, -9.81, 0)\nend\n");
  CliRun run = run_simulate({ring_parts(), dir + "/bad.txt", "-o", dir + "/out.glb"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.err, "simulate: " + dir + "/bad.txt:4:3: unknown action 'Gravty'; did you mean 'Gravity'?\n"
                     "  Gravty (0, -9.81, 0)\n"
                     "  ^\n");
  EXPECT_FALSE(file_exists(dir + "/out.glb"));
}

// An error the run finds (the script parses, but its pieces group has no parts) has
// the parse errors' form: the tool, FILE:LINE:COL, the message.
TEST(SimulateCli, RunErrorsHaveTheParseErrorsForm) {
  const std::string dir = test_output_dir("SimulateCli.RunError");
  const std::string script = "fps 30\nframes 10\ngroup pieces\n  Gravity (0, -9.81, 0)\nend\n";
  write_text(dir + "/needs_parts.txt", script);
  CliRun run = run_simulate({dir + "/needs_parts.txt", "-o", dir + "/out.glb"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.err, "simulate: " + dir + "/needs_parts.txt:3:1: group 'pieces' needs the parts' pieces\n");
  EXPECT_FALSE(file_exists(dir + "/out.glb"));
}

// Standard input is named <stdin>, once, in parse errors and run errors alike.
TEST(SimulateCli, StandardInputIsNamedOnce) {
  const std::string dir = test_output_dir("SimulateCli.Stdin");
  write_text(dir + "/bad.txt", "frames 1\ngroup g\n  Gravty 0 1 0\nend\n");
  CliRun parse = run_simulate({"-", "-o", dir + "/out.glb"}, dir + "/bad.txt");
  EXPECT_EQ(parse.exit_code, 2);
  EXPECT_EQ(parse.err.substr(0, parse.err.find('\n')),
            "simulate: <stdin>:3:3: unknown action 'Gravty'; did you mean 'Gravity'?");
  write_text(dir + "/needs_parts.txt", "frames 1\ngroup pieces\nend\n");
  CliRun run = run_simulate({"-", "-o", dir + "/out.glb"}, dir + "/needs_parts.txt");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.err, "simulate: <stdin>:2:1: group 'pieces' needs the parts' pieces\n");
}

TEST(SimulateCli, ABadTrackPathLeavesNoGlbBehind) {
  const std::string dir = test_output_dir("SimulateCli.BadTrack");
  CliRun run = run_simulate({ring_parts(), kExamples + "/scripts/falling_pile.txt", "-o", dir + "/out.glb", "--track",
                             dir + "/missing/track.csv"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.err, "simulate: " + dir + "/missing/track.csv: cannot write: directory " + dir +
                         "/missing does not exist\n");
  EXPECT_FALSE(file_exists(dir + "/out.glb"));
}

// simulate started in the background, as a shell's `&` would, with `env` (NAME=VALUE,
// or "") added and stderr going to `err_file`.
pid_t start_simulate(const std::vector<std::string>& args, const std::string& env, const std::string& err_file) {
  std::vector<std::string> argv_text{SHARDKIT_SIMULATE_EXE};
  argv_text.insert(argv_text.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : argv_text) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::string env_text = env;
  const pid_t pid = ::fork();
  if (pid != 0) return pid;
  // Only calls that are safe between fork and exec in a threaded process.
  if (!env_text.empty()) ::putenv(env_text.data());
  const int err = ::open(err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644), null = ::open("/dev/null", O_WRONLY);
  if (err < 0 || null < 0 || ::dup2(err, STDERR_FILENO) < 0 || ::dup2(null, STDOUT_FILENO) < 0) ::_exit(127);
  ::execv(argv[0], argv.data());
  ::_exit(127);
}

// The exit code once the process ends (-1 when a signal ended it). A run that
// overstays `seconds` is killed, so a broken test cannot leave it running.
int wait_for_exit(pid_t pid, int seconds) {
  int status = 0;
  for (int waited = 0; ::waitpid(pid, &status, WNOHANG) == 0; ++waited) {
    if (waited == seconds * 20) ::kill(pid, SIGKILL);
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::size_t temporary_files_in(const std::string& dir) {
  std::size_t n = 0;
  for (const std::string& name : list_dir(dir)) n += name.find(".tmp-") != std::string::npos;
  return n;
}

// Polls for up to `seconds` until `dir` holds `count` temporary files.
bool wait_for_temporary_files(const std::string& dir, std::size_t count, int seconds) {
  for (int i = 0; i < seconds * 20; ++i, std::this_thread::sleep_for(std::chrono::milliseconds(50)))
    if (temporary_files_in(dir) >= count) return true;
  return false;
}

// Outputs from an earlier run, which a killed run must leave as they were.
void put_old_outputs(const std::string& dir) {
  for (const char* name : {"out.glb", "track.csv", "particles.csv"}) write_text(dir + "/" + name, "old\n");
}

void expect_old_outputs(const std::string& dir) {
  EXPECT_EQ(list_dir(dir), (std::vector<std::string>{"err.txt", "out.glb", "particles.csv", "track.csv"}));
  for (const char* name : {"out.glb", "track.csv", "particles.csv"}) EXPECT_EQ(read_text(dir + "/" + name), "old\n");
}

// SIGTERM while the three new files are written (a test hook holds the commit until
// they all exist): the temporary files go, the old set stays, exit 143.
TEST(SimulateCli, TerminatedWhileWritingLeavesTheOldOutputsAndNoTemporaryFile) {
  const std::string dir = test_output_dir("SimulateCli.TerminatedWhileWriting");
  put_old_outputs(dir);
  const pid_t pid = start_simulate({ring_parts(), kExamples + "/scripts/smoke_trails.txt", "-o", dir + "/out.glb",
                                    "--track", dir + "/track.csv", "--particle-track", dir + "/particles.csv", "-q"},
                                   "SHARDKIT_TEST_HOLD_COMMIT_MS=60000", dir + "/err.txt");
  const bool staged = wait_for_temporary_files(dir, 3, 60);
  ::kill(pid, SIGTERM);
  EXPECT_EQ(wait_for_exit(pid, 30), 143);
  ASSERT_TRUE(staged) << "the three temporary files never appeared";
  expect_old_outputs(dir);
  EXPECT_EQ(read_text(dir + "/err.txt"), "simulate: terminated\n");
}

// SIGINT in the middle of a long run, before any file is written: exit 130 and the
// old set stays.
TEST(SimulateCli, InterruptedMidRunLeavesTheOldOutputs) {
  const std::string dir = test_output_dir("SimulateCli.InterruptedMidRun");
  put_old_outputs(dir);
  const std::string script = process_output_dir("SimulateCli.Long") + "/long.txt";
  write_text(script, "fps 30\nframes 1000000\ngroup spray capacity=10\n  source velocity=Sphere((0,4,0), 1)\n"
                     "  Source 10 Point((0,0,0))\n  Gravity (0,-9.81,0)\n  KillOld 0.25\n  Move\nend\n");
  const pid_t pid = start_simulate({script, "-o", dir + "/out.glb", "--track", dir + "/track.csv",
                                    "--particle-track", dir + "/particles.csv", "-q"},
                                   "", dir + "/err.txt");
  std::this_thread::sleep_for(std::chrono::milliseconds(700));
  ::kill(pid, SIGINT);
  EXPECT_EQ(wait_for_exit(pid, 30), 130);
  expect_old_outputs(dir);
  EXPECT_EQ(read_text(dir + "/err.txt"), "simulate: interrupted\n");
}

// No output may be another output or an input, under any spelling.
TEST(SimulateCli, AnOutputThatIsAnInputIsRefusedBeforeAnyWork) {
  const std::string dir = test_output_dir("SimulateCli.SameFile");
  const std::string script = dir + "/pile.txt";
  write_text(script, read_text(kExamples + "/scripts/falling_pile.txt"));
  const std::string parts_before = read_text(ring_parts());
  struct Case {
    std::vector<std::string> outputs;
    std::string message;
  };
  const std::vector<Case> cases{
      {{"-o", dir + "/out.glb", "--track", dir + "/./out.glb"}, "--track " + dir + "/./out.glb: the same file as -o " + dir + "/out.glb"},
      {{"-o", dir + "/out.glb", "--particle-track", script}, "--particle-track " + script + ": the same file as SCRIPT " + script},
      {{"-o", ring_parts()}, "-o " + ring_parts() + ": the same file as PARTS " + ring_parts()},
  };
  for (const Case& c : cases) {
    std::vector<std::string> args{ring_parts(), script};
    args.insert(args.end(), c.outputs.begin(), c.outputs.end());
    CliRun run = run_simulate(args);
    EXPECT_EQ(run.exit_code, 2) << c.message;
    EXPECT_EQ(run.err, "simulate: " + c.message + "\n");
  }
  EXPECT_EQ(list_dir(dir), std::vector<std::string>{"pile.txt"});
  EXPECT_EQ(read_text(ring_parts()), parts_before);
}

TEST(SimulateCli, PiecesGroupNeedsParts) {
  const std::string dir = test_output_dir("SimulateCli.NoParts");
  CliRun run = run_simulate({kExamples + "/scripts/falling_pile.txt", "-o", dir + "/out.glb"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
  EXPECT_FALSE(file_exists(dir + "/out.glb"));
}

// A track CSV as node -> frame -> translation.
std::map<std::string, std::vector<std::array<double, 3>>> track_translations(const std::string& csv) {
  std::map<std::string, std::vector<std::array<double, 3>>> out;
  std::vector<std::string> rows = lines(read_text(csv));
  for (std::size_t r = 1; r < rows.size(); ++r) {
    std::stringstream ss(rows[r]);
    std::string frame, time, node, x, y, z;
    std::getline(ss, frame, ','), std::getline(ss, time, ','), std::getline(ss, node, ',');
    std::getline(ss, x, ','), std::getline(ss, y, ','), std::getline(ss, z, ',');
    out[node].push_back({std::stod(x), std::stod(y), std::stod(z)});
  }
  return out;
}

double distance(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
}

// examples/scripts/glued_wall.txt as its comment says to run it: the wall stands
// glued under its own weight, the blast at its top left corner breaks pieces away
// there, and the far end stays where it was. The floor comes out as scenery, which
// Blender imports with the animation.
TEST(SimulateCli, TheGluedWallLosesItsBlastedCornerAndKeepsTheRest) {
  const std::string dir = test_output_dir("SimulateCli.GluedWall");
  CliRun cut = run_fracture({kExamples + "/data/wall.obj", "--voronoi", "60", "--seed", "3", "--density", "1000", "-o",
                             dir + "/wall.glb", "-q"});
  ASSERT_EQ(cut.exit_code, 0) << cut.err;
  CliRun run = run_simulate({dir + "/wall.glb", kExamples + "/scripts/glued_wall.txt", "-o", dir + "/out.glb", "--track",
                             dir + "/track.csv", "-q"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_TRUE(PassesGltfValidator(dir + "/out.glb"));
  const auto track = track_translations(dir + "/track.csv");
  ASSERT_EQ(track.size(), 60u);
  int blasted = 0;
  std::vector<const std::vector<std::array<double, 3>>*> far_end;
  for (const auto& [node, frames] : track) {
    ASSERT_EQ(frames.size(), 90u) << node;
    EXPECT_LT(distance(frames[0], frames[14]), 0.005) << node << " moved before the blast: the glue holds the wall up";
    const double x = frames[0][0], moved = distance(frames[0], frames.back());
    if (x > 0.3) {
      far_end.push_back(&frames);
      // The blast rocks what is left of the wall (one glued body) by a few cm.
      EXPECT_LT(moved, 0.03) << node << " on the far side did not stay standing where it was";
    }
    if (x < -0.5 && moved > 0.2) ++blasted;
  }
  EXPECT_GT(far_end.size(), 10u);
  // Glued, they keep their distances. 3 mm, not 1: a bottom piece there can be crushed
  // loose by the rocking and settle a millimetre or two off (2.3 mm since pieces
  // released from a cluster no longer hop off the floor with the whole wall's
  // support impulse, glue.cpp); a broken bond there would show centimetres.
  for (const auto* a : far_end)
    for (const auto* b : far_end)
      EXPECT_NEAR(distance(a->back(), b->back()), distance(a->front(), b->front()), 3e-3)
          << "the far side is still glued: its pieces keep their distances";
  EXPECT_GE(blasted, 3) << "pieces at the blasted corner broke away";
  EXPECT_NE(read_text(dir + "/out.glb").find("\"collider_000\""), std::string::npos) << "the floor is in the file";
  CliRun blender = run_tool("blender", {"-b", "--factory-startup", "--python", SHARDKIT_BLENDER_CHECK, "--",
                                        dir + "/out.glb", dir + "/track.csv", "30", "0", "20", "60", "89"});
  ASSERT_NE(blender.exit_code, 127) << "blender is not installed: run `make test`, which installs it";
  EXPECT_EQ(blender.exit_code, 0) << blender.out << blender.err;
  EXPECT_NE(blender.out.find("compared 240 transforms, 0 mismatches"), std::string::npos) << blender.out;
  EXPECT_NE(blender.out.find("scenery collider_000: 6 vertices"), std::string::npos) << blender.out;
}

// `scenery FILE` is read relative to the script's folder and written into the output;
// a piece dropped on it rests on it. A missing file is an input error at its line.
TEST(SimulateCli, SceneryFilesAreReadBesideTheScriptAndWritten) {
  const std::string dir = test_output_dir("SimulateCli.Scenery");
  write_text(dir + "/floor.obj", "v -2 -1 -2\nv 2 -1 -2\nv 2 -1 2\nv -2 -1 2\nf 1 3 2\nf 1 4 3\n");
  write_text(dir + "/drop.txt",
             "fps 30\nduration 2\nsubsteps 8\ncontacts 1\nscenery floor.obj\ngroup pieces\n  Gravity (0, -9.81, 0)\n"
             "  Move\nend\n");
  CliRun run = run_simulate({ring_parts(), dir + "/drop.txt", "-o", dir + "/out.glb", "--track", dir + "/track.csv", "-q"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_TRUE(PassesGltfValidator(dir + "/out.glb"));
  EXPECT_NE(read_text(dir + "/out.glb").find("\"scenery_0_floor\""), std::string::npos);
  for (const auto& [node, frames] : track_translations(dir + "/track.csv")) {
    EXPECT_GT(frames.back()[1], -1.0) << node << " fell through the floor";
    EXPECT_LT(frames.back()[1], -0.4) << node << " did not land";
  }
  write_text(dir + "/missing.txt", "frames 2\ncontacts 1\nscenery nothing_here.glb\ngroup pieces\nend\n");
  CliRun missing = run_simulate({ring_parts(), dir + "/missing.txt", "-o", dir + "/missing.glb"});
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_EQ(missing.err.rfind("simulate: " + dir + "/missing.txt:3:9: scenery: ", 0), 0u) << missing.err;
  EXPECT_EQ(std::count(missing.err.begin(), missing.err.end(), '\n'), 1) << missing.err;
  EXPECT_FALSE(file_exists(dir + "/missing.glb"));
}

// Blender (Debian's 3.4, installed by `make test`) imports the baked animation and
// its part world transforms match the track within 1e-4 at chosen frames.
TEST(SimulateCli, BlenderPlaysTheAnimationAsTheTrackSays) {
  const std::string dir = test_output_dir("SimulateCli.Blender");
  // With keys dropped: Blender interpolates quaternions componentwise, and the dropped
  // keys must come back in that player too.
  CliRun run = run_simulate({ring_parts(), kExamples + "/scripts/blast.txt", "-o", dir + "/out.glb", "--track",
                             dir + "/track.csv", "--key-tolerance", "1e-6", "-q"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  CliRun blender = run_tool("blender", {"-b", "--factory-startup", "--python", SHARDKIT_BLENDER_CHECK, "--",
                                        dir + "/out.glb", dir + "/track.csv", "30", "0", "7", "30", "61", "119"});
  ASSERT_NE(blender.exit_code, 127) << "blender is not installed: run `make test`, which installs it";
  EXPECT_EQ(blender.exit_code, 0) << blender.out << blender.err;
  EXPECT_NE(blender.out.find("compared 40 transforms, 0 mismatches"), std::string::npos) << blender.out;
}

}  // namespace
}  // namespace shardkit::test
