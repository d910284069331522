// docs/scale.md: the shot as Slurm jobs (examples/slurm/shot.sh), on a real
// single-node Slurm this test starts (tests/tools/slurm_local.sh): the frames the job
// array renders in chunks are byte for byte the frames of one render run.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>

#include "cli_runner.h"
#include "gltf_validator.h"

namespace shardkit::test {
namespace {

namespace fs = std::filesystem;
const std::string kExamples = SHARDKIT_EXAMPLES_DIR;
const std::string kTools = std::string(SHARDKIT_EXAMPLES_DIR) + "/../tests/tools";

// Stops the test's Slurm however the test ends.
struct LocalSlurm {
  std::string dir;
  ~LocalSlurm() { run_tool(kTools + "/slurm_local.sh", {"stop", dir}); }
};

TEST(Slurm, AJobArrayOfFrameChunksEqualsOneRun) {
  if (geteuid() != 0) GTEST_SKIP() << "slurmd runs jobs as their user: this test needs root (as `make test` on CI)";
  const std::string dir = test_output_dir("Slurm");
  LocalSlurm slurm{dir + "/slurm"};
  CliRun up = run_tool(kTools + "/slurm_local.sh", {"start", slurm.dir});
  ASSERT_NE(up.exit_code, 127) << "slurm-wlm and munge are not installed: run `make test`, which installs them";
  ASSERT_EQ(up.exit_code, 0) << up.out << up.err;
  ::setenv("SLURM_CONF", (slurm.dir + "/slurm.conf").c_str(), 1);
  ::setenv("SIZE", "160x90", 1);  // the Makefile's SIZE, through the jobs' environment: small frames
  CliRun jobs = run_tool("timeout", {"280", kExamples + "/slurm/shot.sh", dir + "/farm", SHARDKIT_BUILD_DIR});
  ::unsetenv("SLURM_CONF");
  ::unsetenv("SIZE");
  ASSERT_EQ(jobs.exit_code, 0) << jobs.out << jobs.err;

  // One run: every frame the chunks cover, in one render.
  CliRun one = run_render({dir + "/farm/shot.glb", "-o", dir + "/one/%04d.exr", "--frames", "0-147:3", "--camera",
                           "game", "--size", "160x90", "--samples", "4", "-q"});
  ASSERT_EQ(one.exit_code, 0) << one.err;
  int compared = 0;
  for (int frame = 0; frame <= 147; frame += 3) {
    char name[16];
    std::snprintf(name, sizeof name, "/%04d.exr", frame);
    const std::string farm = dir + "/farm/frames" + name, alone = dir + "/one" + name;
    ASSERT_TRUE(file_exists(farm)) << farm;
    EXPECT_TRUE(read_text(farm) == read_text(alone)) << "frame " << frame << " differs from the one-run render";
    ++compared;
  }
  EXPECT_EQ(compared, 50);
}

}  // namespace
}  // namespace shardkit::test
