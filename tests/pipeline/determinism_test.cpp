// The promise every tool makes: the same inputs and seed give the same bytes, whatever
// the thread count, the output's name and folder, the input's folder or the working
// directory. Each test runs one job four ways (--threads 1, 2, 3, 8), each way with
// its own output name, its own copy of the inputs in another folder, and its own
// working directory, and compares every byte written.
#include <array>
#include <filesystem>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_runner.h"
#include "gltf_validator.h"

namespace shardkit::test {
namespace {

const std::string kExamples = SHARDKIT_EXAMPLES_DIR;
const std::array<const char*, 4> kThreads{"1", "2", "3", "8"};

// Way k's folder, nested a different depth each time so no path length repeats.
std::string way_dir(const std::string& root, std::size_t k) {
  std::string dir = root + "/way" + std::to_string(k);
  for (std::size_t i = 0; i < k; ++i) dir += "/deeper";
  std::filesystem::create_directories(dir);
  return dir;
}

// Copies a file into dir under its own name and returns the copy's path.
std::string copy_into(const std::string& file, const std::string& dir) {
  const std::string to = dir + "/" + std::filesystem::path(file).filename().string();
  std::filesystem::copy_file(file, to, std::filesystem::copy_options::overwrite_existing);
  return to;
}

TEST(Determinism, FractureBytesIgnoreThreadsNamesFoldersAndWorkingDirectory) {
  const std::string root = test_output_dir("Determinism.Fracture");
  std::vector<std::string> outputs;
  for (std::size_t k = 0; k < kThreads.size(); ++k) {
    const std::string dir = way_dir(root, k);
    const std::string input = copy_into(kExamples + "/data/ring.obj", dir + "/..");
    const std::string output = "ring_cut_" + std::to_string(k) + ".glb";
    CliRun run = run_tool_in(dir, SHARDKIT_FRACTURE_EXE,
                             {input, "-o", output, "--plane", "0.3,0.2,1,-0.05", "--plane=1,-1,0,0.1", "--plane",
                              "0,1,0,0.2", "--threads", kThreads[k], "-q"});
    ASSERT_EQ(run.exit_code, 0) << run.err;
    outputs.push_back(read_text(dir + "/" + output));
  }
  ASSERT_GT(outputs[0].size(), 1000u);
  for (std::size_t k = 1; k < outputs.size(); ++k) EXPECT_EQ(outputs[k], outputs[0]) << "--threads " << kThreads[k];
  EXPECT_EQ(outputs[0].find(root), std::string::npos) << "a path reached the output";
}

// Voronoi cells and a second level: random seeds, parallel clipping and capping,
// per-part jobs, and a points file named by a different path each way.
TEST(Determinism, FractureCellsIgnoreThreadsNamesFoldersAndWorkingDirectory) {
  const std::string root = test_output_dir("Determinism.FractureCells");
  std::vector<std::string> outputs, points_outputs;
  for (std::size_t k = 0; k < kThreads.size(); ++k) {
    const std::string dir = way_dir(root, k);
    const std::string input = copy_into(kExamples + "/data/ring.obj", dir + "/..");
    const std::string output = "ring_cells_" + std::to_string(k) + ".glb";
    CliRun run = run_tool_in(dir, SHARDKIT_FRACTURE_EXE,
                             {input, "-o", output, "--voronoi", "12", "--seed", "5", "--levels", "2", "--level-counts",
                              "3", "--threads", kThreads[k], "-q"});
    ASSERT_EQ(run.exit_code, 0) << run.err;
    outputs.push_back(read_text(dir + "/" + output));
    write_text(dir + "/../seeds.txt", "# seeds\n0.4 0 0\n-0.4 0.1 0\n0 0.4 0.05\n0 -0.4 0\n");
    const std::string points_output = "ring_points_" + std::to_string(k) + ".glb";
    run = run_tool_in(dir, SHARDKIT_FRACTURE_EXE,
                      {input, "-o", points_output, "--points", dir + "/../seeds.txt", "--threads", kThreads[k], "-q"});
    ASSERT_EQ(run.exit_code, 0) << run.err;
    points_outputs.push_back(read_text(dir + "/" + points_output));
  }
  ASSERT_GT(outputs[0].size(), 1000u);
  for (std::size_t k = 1; k < outputs.size(); ++k) {
    EXPECT_EQ(outputs[k], outputs[0]) << "--threads " << kThreads[k];
    EXPECT_EQ(points_outputs[k], points_outputs[0]) << "--threads " << kThreads[k];
  }
  EXPECT_EQ(outputs[0].find(root), std::string::npos) << "a path reached the output";
  EXPECT_EQ(points_outputs[0].find(root), std::string::npos) << "a path reached the output";
}

TEST(Determinism, SimulateBytesIgnoreThreadsNamesFoldersAndWorkingDirectory) {
  const std::string root = test_output_dir("Determinism.Simulate");
  std::vector<std::string> outputs;
  for (std::size_t k = 0; k < kThreads.size(); ++k) {
    const std::string dir = way_dir(root, k);
    const std::string parts = copy_into(ring_parts(), dir);
    const std::string script = copy_into(kExamples + "/scripts/smoke_trails.txt", dir + "/..");
    const std::string n = std::to_string(k);
    CliRun run = run_tool_in(dir, SHARDKIT_SIMULATE_EXE,
                             {parts, script, "-o", "blast" + n + ".glb", "--track", "pieces" + n + ".csv",
                              "--particle-track", "smoke" + n + ".jsonl", "--threads", kThreads[k], "-q"});
    ASSERT_EQ(run.exit_code, 0) << run.err;
    outputs.push_back(read_text(dir + "/blast" + n + ".glb") + read_text(dir + "/pieces" + n + ".csv") +
                      read_text(dir + "/smoke" + n + ".jsonl"));
  }
  ASSERT_GT(outputs[0].size(), 100000u);
  for (std::size_t k = 1; k < outputs.size(); ++k) EXPECT_EQ(outputs[k], outputs[0]) << "--threads " << kThreads[k];
  EXPECT_EQ(outputs[0].find(root), std::string::npos) << "a path reached the output";
}

// Contacts (Bullet) step on one thread; the engine's other work around them does not
// move their bits either.
TEST(Determinism, SimulateContactsIgnoreThreads) {
  const std::string root = test_output_dir("Determinism.SimulateContacts");
  std::vector<std::string> outputs;
  for (std::size_t k = 0; k < kThreads.size(); ++k) {
    const std::string out = root + "/pile" + std::to_string(k) + ".glb";
    CliRun run = run_simulate({ring_parts(), kExamples + "/scripts/falling_pile_contacts.txt", "-o", out, "--threads",
                               kThreads[k], "-q"});
    ASSERT_EQ(run.exit_code, 0) << run.err;
    outputs.push_back(read_text(out));
  }
  ASSERT_GT(outputs[0].size(), 10000u);
  for (std::size_t k = 1; k < outputs.size(); ++k) EXPECT_EQ(outputs[k], outputs[0]) << "--threads " << kThreads[k];
}

// Many pieces, so the narrow phase really runs on several threads (contacts/
// parallel_dispatch.cpp), glue breaking and the floor's scenery node: the glued-wall
// example's output has the same bytes for every thread count.
TEST(Determinism, SimulateGluedWallIgnoresThreads) {
  const std::string root = test_output_dir("Determinism.GluedWall");
  CliRun cut = run_fracture({kExamples + "/data/wall.obj", "--voronoi", "60", "--seed", "3", "--density", "1000", "-o",
                             root + "/wall.glb", "-q"});
  ASSERT_EQ(cut.exit_code, 0) << cut.err;
  std::vector<std::string> outputs;
  for (std::size_t k = 0; k < kThreads.size(); ++k) {
    const std::string out = root + "/blast" + std::to_string(k) + ".glb";
    CliRun run = run_simulate({root + "/wall.glb", kExamples + "/scripts/glued_wall.txt", "-o", out, "--threads",
                               kThreads[k], "-q"});
    ASSERT_EQ(run.exit_code, 0) << run.err;
    outputs.push_back(read_text(out));
  }
  for (std::size_t k = 1; k < outputs.size(); ++k) EXPECT_EQ(outputs[k], outputs[0]) << "--threads " << kThreads[k];
}

TEST(Determinism, RenderBytesIgnoreThreadsJobsNamesFoldersAndWorkingDirectory) {
  const std::string root = test_output_dir("Determinism.Render");
  const std::string scene = process_output_dir("Determinism.Render") + "/ring_blast.glb";
  ASSERT_EQ(run_simulate({ring_parts(), kExamples + "/scripts/smoke_trails.txt", "-o", scene, "-q"}).exit_code, 0);
  const std::array<const char*, 4> jobs{"0", "1", "2", "3"};
  std::vector<std::string> outputs;
  for (std::size_t k = 0; k < kThreads.size(); ++k) {
    const std::string dir = way_dir(root, k);
    const std::string input = copy_into(scene, dir + "/..");
    const std::string frames = "frames" + std::to_string(k);
    CliRun run = run_tool_in(dir, SHARDKIT_RENDER_EXE,
                             {input, "-o", frames + "/f%04d.exr", "--frames", "20-24", "--png", "--size", "48x27",
                              "--samples", "1", "--threads", kThreads[k], "--jobs", jobs[k], "-q"});
    ASSERT_EQ(run.exit_code, 0) << run.err;
    std::string bytes;
    for (const std::string& name : list_dir(dir + "/" + frames)) bytes += name + read_text(dir + "/" + frames + "/" + name);
    outputs.push_back(bytes);
  }
  ASSERT_GT(outputs[0].size(), 5000u);  // 5 EXRs and PNGs
  for (std::size_t k = 1; k < outputs.size(); ++k)
    EXPECT_EQ(outputs[k], outputs[0]) << "--threads " << kThreads[k] << " --jobs " << jobs[k];
  EXPECT_EQ(outputs[0].find(root), std::string::npos) << "a path reached an EXR header";
}

// gzip's rule: binary data is not written to a terminal.
TEST(Determinism, BinaryGlbIsNotWrittenToATerminal) {
  const std::string dir = test_output_dir("Determinism.Terminal");
  CliRun fracture = run_tool_on_terminal(SHARDKIT_FRACTURE_EXE, {kExamples + "/data/ring.obj", "-o", "-", "--plane", "0,0,1,0"});
  EXPECT_EQ(fracture.exit_code, 2);
  EXPECT_NE(fracture.out.find("fracture: -o -: refusing to write a binary GLB to a terminal; redirect standard "
                              "output to a file or a pipe"),
            std::string::npos)
      << fracture.out;
  EXPECT_EQ(fracture.out.find("glTF"), std::string::npos);
  CliRun simulate = run_tool_on_terminal(SHARDKIT_SIMULATE_EXE,
                                         {ring_parts(), kExamples + "/scripts/falling_pile.txt", "-o", "-"});
  EXPECT_EQ(simulate.exit_code, 2);
  EXPECT_NE(simulate.out.find("simulate: -o -: refusing to write a binary GLB to a terminal"), std::string::npos)
      << simulate.out;
}

}  // namespace
}  // namespace shardkit::test
