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
#include "shardkit/result.h"
#include "shardkit/vec.h"

namespace shardkit::cli {

// The EXR channel groups --aov picks.
struct AovSelection {
  bool rgba = true, z = true, n = true, id = true;
};

// How far apart two images may be, per EXR channel (R, G, B, A, Z, N.X, N.Y, N.Z, id).
struct ChannelTolerance {
  double max_rmse = 0, max_diff = 0;
  std::optional<double> max_pixels;  // differing pixels allowed; none = not checked
  bool max_pixels_percent = false;    // max_pixels is a percentage of the image's pixels
};

struct CompareCommand {
  std::string first, second;  // A.exr B.exr
  std::string diff;           // --diff OUT.exr
  std::map<std::string, ChannelTolerance> tolerance;  // by channel; "" = every other channel
  const ChannelTolerance& for_channel(const std::string& channel) const;
};

struct RenderCommand {
  std::string scene;     // SCENE.glb
  std::string output;    // -o pattern, e.g. frames/%04d.exr
  FrameRange frames;
  int width = 1280, height = 720;
  int samples = 4;
  std::array<double, 4> background{0, 0, 0, 0};  // straight RGBA, linear
  std::string camera;                             // --camera NAME
  std::optional<Vec3> eye, target;                // --eye / --target
  double fov_degrees = 45;                        // vertical
  AovSelection aovs;
  bool png = false;
  unsigned jobs = 1;
  bool gpu = false;
  std::optional<std::uint64_t> seed;  // accepted for pipeline uniformity; render has no randomness
  bool quiet = false, verbose = false, show_help = false, show_version = false;
  std::optional<CompareCommand> compare;  // --compare A.exr B.exr: no rendering at all
};

// Errors are usage errors: one line, exit code 2.
Result<RenderCommand> parse_render_command(const std::vector<std::string>& args);
std::string render_usage();
std::string render_version();

}  // namespace shardkit::cli
