// render: a thin front-end. Parse arguments, read the scene, pick the frames and the
// camera, render on N jobs, write EXR (and PNG) files; or compare two EXRs. Errors
// map to exit codes through cli/common/tool.h (0 ok, 1 internal or beyond tolerance,
// 2 usage or input).
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <string>
#include <vector>

#include "compare.h"
#include "progress_bar.h"
#include "render_jobs.h"
#include "settings.h"
#include "shardkit/build_info.h"
#include "shardkit/io/decode_image.h"
#include "shardkit/io/output_paths.h"
#include "shardkit/io/read_render_input.h"
#include "shardkit/parallel.h"
#include "shardkit/render/camera.h"
#include "shardkit/render/renderer.h"
#include "shardkit/timer.h"
#include "tool.h"

namespace {

using namespace shardkit;

constexpr double kPi = 3.14159265358979323846;

Result<render::Camera> named_camera(const RenderInput& input, const std::string& name) {
  std::string names;
  for (const SceneCamera& c : input.cameras) {
    if (c.name == name) return render::scene_camera(c);
    names += (names.empty() ? "" : ", ") + c.name;
  }
  if (names.empty()) return input_error("--camera " + name + ": the scene has no cameras");
  return input_error("--camera " + name + ": no such camera; the scene has: " + names);
}

// A named camera the track animates (a script's moving camera): one per frame.
std::vector<render::Camera> camera_path(const RenderInput& input, const std::string& name) {
  std::vector<render::Camera> path;
  for (const SceneCamera& c : input.cameras) {
    if (c.name != name) continue;
    for (std::size_t f = 0; f < c.track_position.size(); ++f) {
      SceneCamera at = c;
      at.position = c.track_position[f];
      at.rotation = c.track_rotation[f];
      path.push_back(render::scene_camera(at));
    }
    break;
  }
  return path;
}

// --eye/--target: near and far planes hug the animation's bounds, so depth
// precision does not depend on a fixed range.
render::Camera look_at_camera(const RenderInput& input, const cli::RenderCommand& cmd) {
  render::Camera camera;
  camera.eye = *cmd.eye;
  camera.target = *cmd.target;
  camera.yfov = cmd.fov_degrees * kPi / 180;
  render::Sphere bounds = render::animation_bounds(input);
  const Vec3 d = camera.eye - bounds.centre;
  const double distance = std::sqrt(dot(d, d));
  camera.znear = std::max(distance - bounds.radius, bounds.radius * 1e-3) * 0.5;
  camera.zfar = (distance + bounds.radius) * 2;
  render::fit_depth_to_scenery(input, camera);
  return camera;
}

Result<render::Camera> pick_camera(const RenderInput& input, const cli::RenderCommand& cmd) {
  if (!cmd.camera.empty()) return named_camera(input, cmd.camera);
  if (cmd.eye) return look_at_camera(input, cmd);
  return render::auto_camera(input, double(cmd.width) / cmd.height, cmd.fov_degrees * kPi / 180);
}

Result<std::vector<DecodedImage>> decode_textures(const RenderInput& input) {
  // The parts' images, then each scenery's (Renderer::load's order).
  std::vector<const Image*> images;
  for (const Image& image : input.scene.images) images.push_back(&image);
  for (const Scenery& scenery : input.scene.scenery)
    for (const Image& image : scenery.images) images.push_back(&image);
  std::vector<DecodedImage> textures;
  for (const Image* image : images) {
    Result<DecodedImage> decoded = io::decode_image(*image);
    if (!decoded) return decoded.error();
    textures.push_back(std::move(*decoded));
  }
  return textures;
}

render::RenderSettings renderer_settings(const cli::RenderCommand& cmd) {
  render::RenderSettings s;
  s.width = cmd.width;
  s.height = cmd.height;
  s.samples = cmd.samples;
  s.background = cmd.background;
  s.device = cmd.gpu ? render::Device::Gpu : render::Device::Software;
  s.motion_blur = cmd.motion_blur;
  s.motion_samples = cmd.motion_samples;
  return s;
}

// The frames and their previews must not overwrite the scene they are drawn from.
Status check_frames_spare_the_scene(const cli::RenderCommand& cmd, const cli::FramePattern& pattern,
                                    const std::vector<int>& frames) {
  std::vector<io::NamedPath> outputs;
  for (int frame : frames) {
    const std::string exr = pattern.format(frame);
    outputs.push_back({"-o", exr});
    if (cmd.png) outputs.push_back({"--png", cli::png_path_for(exr)});
  }
  if (!cmd.contact_sheet.empty()) outputs.push_back({"--contact-sheet", cmd.contact_sheet});
  return io::check_distinct_files(outputs, {{"SCENE", cmd.scene}});
}

// Everything that can be wrong with the request is checked before the first frame
// is drawn, so a bad request leaves no files at all.
Result<cli::FrameJobs> plan(const cli::RenderCommand& cmd, const RenderInput& input,
                            const std::vector<DecodedImage>& textures) {
  cli::FrameJobs work;
  Result<std::vector<int>> frames = cli::select_frames(cmd.frames, input.track.frames);
  if (!frames) return frames.error();
  Result<cli::FramePattern> pattern = cli::parse_frame_pattern(cmd.common.output);
  if (!pattern) return pattern.error();
  if (!pattern->has_field && frames->size() > 1)
    return input_error("-o " + cmd.common.output + ": " + std::to_string(frames->size()) +
                       " frames but no frame field in the name (add %04d or ####, or pick one frame with --frames)");
  if (Status s = check_frames_spare_the_scene(cmd, *pattern, *frames); !s) return s.error();
  Result<render::Camera> camera = pick_camera(input, cmd);
  if (!camera) return camera.error();
  work.input = &input;
  work.textures = &textures;
  work.settings = renderer_settings(cmd);
  work.camera = *camera;
  if (!cmd.camera.empty()) work.frame_cameras = camera_path(input, cmd.camera);
  work.frames = std::move(*frames);
  work.pattern = *pattern;
  work.aovs = cmd.aovs;
  work.compression = cmd.compression;
  work.png = cmd.png;
  work.sheet_factor = cmd.contact_sheet.empty() ? 0 : cli::sheet_factor(cmd.width);
  const cli::JobPlan jobs = cli::plan_jobs(cmd.common.threads, cmd.jobs, work.frames.size());
  work.jobs = jobs.jobs;
  work.raster_threads = jobs.raster_threads;
  work.settings.threads = jobs.raster_threads;  // a job's share, for loading its scene
  work.software = std::string("shardkit render ") + kVersion;
  return work;
}

int run_render(const cli::RenderCommand& cmd) {
  SteadyTime start = now();
  Result<RenderInput> input = io::read_render_input(cmd.scene);
  if (!input) return cli::fail(input.error());
  Result<std::vector<DecodedImage>> textures = decode_textures(*input);
  if (!textures) return cli::fail({textures.error().kind, cmd.scene + ": " + textures.error().message});
  Result<cli::FrameJobs> work = plan(cmd, *input, *textures);
  if (!work) return cli::fail(work.error());
  const double read_ms = ms_since(start);

  cli::ProgressBar bar("render", !cmd.common.quiet());
  bar.stage("frames");
  const std::size_t total = work->frames.size();
  work->on_frame = [&](std::size_t done) { bar.update(double(done) / double(total)); };
  start = now();
  // Each job's writer thread compresses one frame while the job renders the next; the
  // compression itself runs on OpenEXR's pool over the whole thread budget.
  io::set_exr_threads(cmd.common.threads);
  Result<cli::FrameJobsReport> report = cli::render_frame_jobs(*work);
  bar.finish();
  if (!report) return cli::fail(report.error());
  if (!cmd.contact_sheet.empty())
    if (Status s = cli::write_contact_sheet(report->thumbnails, cmd.sheet_columns, cmd.contact_sheet); !s)
      return cli::fail(s.error());
  if (!cmd.common.quiet())
    for (const std::string& w : report->warnings) cli::warn(cmd.scene + ": " + w);
  if (cmd.common.verbose()) {
    auto plural = [](unsigned n) { return n == 1 ? "" : "s"; };
    std::fprintf(stderr, "render: %s: %zu frames at %dx%d, %d samples, %u job%s x %u rasteriser thread%s on %s -> %s\n",
                 cmd.scene.c_str(), total, cmd.width, cmd.height, report->samples, work->jobs, plural(work->jobs),
                 work->raster_threads, plural(work->raster_threads), report->renderer.c_str(),
                 cmd.common.output.c_str());
    std::fprintf(stderr, "  read %.1f ms, render %.1f ms, write %.1f ms (per-frame sums), wall %.1f ms\n", read_ms,
                 report->render_ms, report->write_ms, ms_since(start));
  }
  return 0;
}

int run(const cli::RenderCommand& cmd) { return cmd.compare ? cli::run_compare(*cmd.compare) : run_render(cmd); }

}  // namespace

int main(int argc, char** argv) {
  return shardkit::cli::run_tool<shardkit::cli::RenderCommand>(
      {"render", shardkit::cli::parse_render_command, shardkit::cli::render_usage, shardkit::cli::render_version,
       run},
      argc, argv);
}
