// simulate end to end: fracture's parts in, an animated GLB and tracks out, checked
// by the glTF-Validator and by Blender.
#include <sstream>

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

TEST(SimulateCli, PiecesGroupNeedsParts) {
  const std::string dir = test_output_dir("SimulateCli.NoParts");
  CliRun run = run_simulate({kExamples + "/scripts/falling_pile.txt", "-o", dir + "/out.glb"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
  EXPECT_FALSE(file_exists(dir + "/out.glb"));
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
