// Rendering a list of frames on N jobs in one process: each job is a thread with its
// own Renderer (and so its own EGL context), and frame k of the list goes to job
// k % N. Frames share nothing but the read-only scene, so the files do not depend on
// N, on the order the jobs finish in, or on which other frames the run renders.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "contact_sheet.h"
#include "frame_pattern.h"
#include "settings.h"
#include "shardkit/image.h"
#include "shardkit/render/renderer.h"
#include "shardkit/render_input.h"
#include "shardkit/result.h"

namespace shardkit::cli {

struct FrameJobs {
  const RenderInput* input = nullptr;
  const std::vector<DecodedImage>* textures = nullptr;
  render::RenderSettings settings;
  render::Camera camera;
  std::vector<render::Camera> frame_cameras;  // an animated camera: one per animation frame (else camera)
  std::vector<int> frames;
  FramePattern pattern;
  AovSelection aovs;
  io::ExrCompression compression = io::ExrCompression::Zip;
  bool png = false;
  int sheet_factor = 0;  // > 0: keep each frame's thumbnail, shrunk by it, for --contact-sheet
  unsigned jobs = 1;
  unsigned raster_threads = 0;  // llvmpipe threads a job, set through LP_NUM_THREADS (0 = Mesa's default)
  std::string software;                            // FrameImage::software
  std::function<void(std::size_t done)> on_frame;  // called under a lock, in any order
};

struct FrameJobsReport {
  std::string renderer;   // the GL renderer's description, from the first job
  int samples = 0;        // the MSAA samples GL gave
  std::vector<std::string> warnings;  // the first job's, from loading the scene
  double render_ms = 0;   // summed over frames: draw, resolve, read back
  double write_ms = 0;    // summed over frames: EXR (and PNG) encode and write
  std::vector<Thumbnail> thumbnails;  // with sheet_factor: one a frame, in the frame list's order
};

// How a thread budget is shared between frames at once (jobs) and llvmpipe's
// rasteriser threads within each. llvmpipe's per-draw setup runs on the job's own
// thread, so several jobs keep more cores busy than one job with many rasteriser
// threads; each job still gets a share of the rest for the fill.
struct JobPlan {
  unsigned jobs = 1;
  unsigned raster_threads = 1;
};
// threads: the budget (0 = every hardware thread); jobs: as asked (0 = chosen here);
// never more jobs than frames.
[[nodiscard]] JobPlan plan_jobs(unsigned threads, unsigned jobs, std::size_t frames);

// Stops at the first error; of several jobs' errors the one of the earliest frame
// is returned, so the message does not depend on timing. Files of frames already
// written stay (each is whole); nothing is left half-written.
Result<FrameJobsReport> render_frame_jobs(const FrameJobs& work);

// The PNG preview's name: the EXR's with its extension replaced.
std::string png_path_for(const std::string& exr_path);

}  // namespace shardkit::cli
