// render's command line, parsed into typed settings. Parsing never touches files:
// whatever needs the scene (camera names, the frame range) is checked after reading.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "frame_pattern.h"
#include "shardkit/io/exr.h"
#include "shardkit/result.h"
#include "shardkit/vec.h"
#include "tool.h"

namespace shardkit::cli {

// The EXR channel groups --aov picks. P is written only when asked for: three float
// channels of world positions compress poorly and nearly double a 1080p frame's EXR
// time (docs/render.md).
// v (motion vectors) likewise: they need the previous and next frames' transforms,
// and four more float channels.
struct AovSelection {
  bool rgba = true, z = true, n = true, p = false, v = false, id = true;
};

// How far apart two images may be in one EXR channel (R, G, B, A, Z, N.X, N.Y, N.Z,
// id): at most max_pixels pixels differ by more than max_diff, and the rmse of the
// others is at most max_rmse. Every default is 0: an exact match.
struct ChannelTolerance {
  double max_rmse = 0, max_diff = 0, max_pixels = 0;
  bool max_pixels_percent = false;  // max_pixels is a percentage of the image's pixels
};

// The values given on the command line for one channel (or, under "", for all).
struct ToleranceGiven {
  std::optional<double> max_rmse, max_diff, max_pixels;
  bool max_pixels_percent = false;
};

struct CompareCommand {
  std::string first, second;  // A.exr B.exr
  std::string diff;           // --diff OUT.exr
  std::map<std::string, ToleranceGiven> given;  // by channel; "" = every channel
  // A channel's own values over the ones for every channel, over the defaults, so
  // the order of the options on the line does not matter.
  ChannelTolerance for_channel(const std::string& channel) const;
};

struct RenderCommand {
  CommonOptions common;  // -o pattern, e.g. frames/%04d.exr; --seed accepted, render has no randomness
  std::string scene;     // SCENE.glb
  FrameRange frames;
  int width = 1280, height = 720;
  int samples = 4;
  std::array<double, 4> background{0, 0, 0, 0};  // straight RGBA, linear
  std::string camera;                             // --camera NAME
  std::optional<Vec3> eye, target;                // --eye / --target
  double fov_degrees = 45;                        // vertical
  AovSelection aovs;
  double motion_blur = 0;  // --motion-blur SHUTTER: the open shutter as a fraction of a frame; 0 = none
  int motion_samples = 8;  // --motion-samples N: sub-frame renders averaged into the beauty
  io::ExrCompression compression = io::ExrCompression::Zip;
  bool png = false;
  std::string contact_sheet;  // --contact-sheet FILE.png: every frame shrunk into one PNG
  int sheet_columns = 0;      // --sheet-columns N; 0 = ceil(sqrt(frames))
  unsigned jobs = 0;     // frames at once; 0 = chosen from --threads (render_jobs.h)
  bool gpu = false;
  std::optional<CompareCommand> compare;  // --compare A.exr B.exr: no rendering at all
};

// Errors are usage errors: one line, exit code 2.
Result<RenderCommand> parse_render_command(const std::vector<std::string>& args);
std::string render_usage();
std::string render_version();

}  // namespace shardkit::cli
