// A script's `camera`: simulate writes it as a glTF camera node (animated when it
// moves), render --camera follows it frame by frame, and the motion AOV counts the
// camera's own motion.
#include <gtest/gtest.h>

#include <cmath>

#include "cli_runner.h"
#include "gltf_validator.h"
#include "shardkit/io/exr.h"

namespace shardkit::test {
namespace {

// The ring, still (no actions move it), with a dolly and a fixed camera where the
// dolly is at frame 15 (t = 0.5 s at 30 fps).
const char* kScript =
    "fps 30\n"
    "frames 31\n"
    "camera dolly eye=(0, 1, 8) target=(0, 0, 0) fov=40 velocity=(2, 0, 0)\n"
    "camera there eye=(1, 1, 8) target=(1, 0, 0) fov=40\n"
    "group pieces\n"
    "  Move\n"
    "end\n";

const std::string& dolly_scene() {
  static const std::string path = [] {
    const std::string dir = process_output_dir("CameraCli.Scene");
    write_text(dir + "/dolly.txt", kScript);
    CliRun run = run_simulate({ring_parts(), dir + "/dolly.txt", "-o", dir + "/dolly.glb", "--track",
                               dir + "/dolly.csv", "-q"});
    EXPECT_EQ(run.exit_code, 0) << run.err;
    return dir + "/dolly.glb";
  }();
  return path;
}

TEST(CameraCli, ScriptCamerasAreGltfCameraNodesAnimatedWhenTheyMove) {
  EXPECT_TRUE(PassesGltfValidator(dolly_scene()));
  const nlohmann::json doc = glb_json(read_text(dolly_scene()));
  ASSERT_EQ(doc["cameras"].size(), 2u);
  EXPECT_NEAR(doc["cameras"][0]["perspective"]["yfov"].get<double>(), 40 * M_PI / 180, 1e-12);
  int dolly = -1, there = -1;
  for (std::size_t i = 0; i < doc["nodes"].size(); ++i) {
    const auto& n = doc["nodes"][i];
    if (n.value("name", "") == "dolly") dolly = int(i);
    if (n.value("name", "") == "there") there = int(i);
  }
  ASSERT_GE(dolly, 0);
  ASSERT_GE(there, 0);
  const auto& roots = doc["scenes"][0]["nodes"];
  EXPECT_NE(std::find(roots.begin(), roots.end(), dolly), roots.end()) << "a camera rig at the scene's root";
  int dolly_channels = 0, there_channels = 0;
  for (const auto& ch : doc["animations"][0]["channels"]) {
    dolly_channels += ch["target"]["node"] == dolly;
    there_channels += ch["target"]["node"] == there;
  }
  EXPECT_EQ(dolly_channels, 2);
  EXPECT_EQ(there_channels, 0) << "a camera that stays is not animated";
}

// Blender imports both cameras and plays the dolly: (0, 1, 8) at frame 0, (1, 1, 8)
// at frame 15 (2 units a second at 30 fps).
TEST(CameraCli, BlenderPlaysTheDolly) {
  const std::string csv = dolly_scene().substr(0, dolly_scene().size() - 4) + ".csv";
  CliRun blender = run_tool("blender", {"-b", "--factory-startup", "--python", SHARDKIT_BLENDER_CHECK, "--",
                                        dolly_scene(), csv, "30", "0", "15"});
  ASSERT_NE(blender.exit_code, 127) << "blender is not installed: run `make test`, which installs it";
  EXPECT_EQ(blender.exit_code, 0) << blender.out << blender.err;
  for (const char* line : {"camera dolly frame 0: 0.0000 1.0000 8.0000", "camera dolly frame 15: 1.0000 1.0000 8.0000",
                           "camera there frame 0: 1.0000 1.0000 8.0000"})
    EXPECT_NE(blender.out.find(line), std::string::npos) << line << "\n" << blender.out;
}

// --camera dolly at frame 15 sees what the fixed camera at the dolly's frame-15 place
// sees (to the floats the keys are stored in).
TEST(CameraCli, RenderFollowsTheAnimatedCamera) {
  const std::string dir = test_output_dir("CameraCli.Follow");
  for (const char* name : {"dolly", "there"}) {
    CliRun run = run_render({dolly_scene(), "--camera", name, "-o", dir + "/" + name + "_%04d.exr", "--frames", "15",
                             "--size", "160x90", "--samples", "1", "-q"});
    ASSERT_EQ(run.exit_code, 0) << run.err;
  }
  Result<FrameImage> a = io::read_exr(dir + "/dolly_0015.exr"), b = io::read_exr(dir + "/there_0015.exr");
  ASSERT_TRUE(a.ok() && b.ok());
  int ring = 0, differ = 0;
  for (std::size_t i = 0; i < a->id.size(); ++i) {
    ring += a->id[i] != 0;
    differ += a->id[i] != b->id[i];
  }
  EXPECT_GT(ring, 200);
  EXPECT_LE(differ, 3) << "edge pixels may flip";
  CliRun first = run_render({dolly_scene(), "--camera", "dolly", "-o", dir + "/d0.exr", "--frames", "0", "--size",
                             "160x90", "--samples", "1", "-q"});
  ASSERT_EQ(first.exit_code, 0);
  Result<FrameImage> start = io::read_exr(dir + "/d0.exr");
  ASSERT_TRUE(start.ok());
  EXPECT_NE(start->id, a->id) << "the dolly moved between frames 0 and 15";
}

// The ring stands still and the camera moves right 2/30 a frame: every point of the
// ring moves left on screen by that times the focal length over its depth.
TEST(CameraCli, VectorsOfAStillSceneSeenFromAMovingCamera) {
  const std::string dir = test_output_dir("CameraCli.Vectors");
  CliRun run = run_render({dolly_scene(), "--camera", "dolly", "-o", dir + "/v_%04d.exr", "--frames", "15", "--size",
                           "160x90", "--samples", "1", "--aov", "z,v,id", "-q"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  Result<FrameImage> im = io::read_exr(dir + "/v_0015.exr");
  ASSERT_TRUE(im.ok());
  const double focal = 45 / std::tan(20 * M_PI / 180);  // pixels: half the height over tan(fov / 2)
  const double step = 2.0 / 30;
  int checked = 0;
  for (std::size_t i = 0; i < im->id.size(); ++i) {
    if (im->id[i] == 0) continue;
    const double expected = -step * focal / im->depth[i];
    EXPECT_NEAR(im->motion[i * 4], expected, 0.01 * std::abs(expected) + 1e-3) << i;
    EXPECT_NEAR(im->motion[i * 4 + 1], 0, 1e-3) << i;
    EXPECT_NEAR(im->motion[i * 4 + 2], expected, 0.01 * std::abs(expected) + 1e-3) << i;
    ++checked;
  }
  EXPECT_GT(checked, 200);
}

TEST(CameraCli, BadCameraLinesAreScriptErrors) {
  const std::string dir = test_output_dir("CameraCli.Errors");
  struct Case {
    const char* line;
    const char* message;
  };
  const Case cases[] = {
      {"camera eye=(0, 0, 1) target=(0, 0, 0)", "camera needs a name, e.g. 'camera shot eye=(0, 2, 10) target=(0, 0, 0)'"},
      {"camera a eye=(0, 0, 1)", "camera 'a' needs eye= and target="},
      {"camera a eye=(0, 0, 1) target=(0, 0, 1)", "camera 'a': eye and target are the same point"},
      {"camera a eye=(0, 0, 1) target=(0, 0, 0) fov=180", "camera: fov must be between 0 and 180 degrees, got 180"},
      {"camera a eye=(0, 0, 1) target=(0, 0, 0) zoom=2", "camera: unknown setting 'zoom'"},
      {"camera a eye=(0, 1, 0) target=(0, 0, 0)", "camera 'a': up is parallel to the view direction (or 0)"},
  };
  for (const Case& c : cases) {
    write_text(dir + "/bad.txt", std::string("frames 2\n") + c.line + "\n");
    CliRun run = run_simulate({ring_parts(), dir + "/bad.txt", "-o", dir + "/bad.glb", "-q"});
    EXPECT_EQ(run.exit_code, 2) << c.line;
    EXPECT_NE(run.err.find(c.message), std::string::npos) << run.err;
  }
}

}  // namespace
}  // namespace shardkit::test
