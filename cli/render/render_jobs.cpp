#include "render_jobs.h"

#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <optional>
#include <thread>

#include "shardkit/io/exr.h"
#include "shardkit/io/png_preview.h"
#include "shardkit/guard.h"
#include "shardkit/parallel.h"
#include "shardkit/timer.h"

namespace shardkit::cli {
namespace {

// What the jobs share: the first error (by frame), the totals, progress.
struct Shared {
  std::mutex mutex;
  std::optional<std::pair<std::size_t, Error>> first_error;  // index into frames
  FrameJobsReport report;
  std::size_t done = 0;

  void fail(std::size_t index, Error e) {
    std::lock_guard lock(mutex);
    if (!first_error || index < first_error->first) first_error = {index, std::move(e)};
  }
  // Jobs stop taking frames after an error before theirs: later frames would be
  // wasted work, and earlier ones still run so the reported error is the earliest.
  bool stopped_before(std::size_t index) {
    std::lock_guard lock(mutex);
    return first_error && first_error->first < index;
  }
};

// `-o frames/%04d.exr` is the usual request, so the folders are made as needed.
Status make_parent(const std::string& path) {
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  if (parent.empty()) return {};
  std::error_code ec;
  std::filesystem::create_directories(parent, ec);
  if (ec) return input_error(parent.string() + ": cannot create the folder: " + ec.message());
  return {};
}

// The AOVs the user left out are dropped before writing, so the EXR lacks them.
// The EXR and its preview are one set, so a frame is never left with a preview of
// another run. The colour is only set aside, since the preview needs it even when
// the EXR does not.
Status write_frame(const FrameJobs& work, FrameImage& image, const std::string& path) {
  std::vector<float> colour;
  if (!work.aovs.rgba) colour.swap(image.rgba);
  if (!work.aovs.z) image.depth.clear();
  if (!work.aovs.n) image.normal.clear();
  if (!work.aovs.p) image.position.clear();
  if (!work.aovs.id) image.id.clear();
  if (Status s = make_parent(path); !s) return s;
  io::OutputSet files;
  if (Status s = io::write_exr(image, path, files, work.compression); !s) return s;
  if (work.png) {
    if (!work.aovs.rgba) image.rgba.swap(colour);
    if (Status s = io::write_png_preview(image, png_path_for(path), files); !s) return s;
  }
  return files.commit();
}

// A job's renderer with the scene loaded; the first job also reports on it.
Result<std::unique_ptr<render::Renderer>> start_renderer(const FrameJobs& work, unsigned job, Shared& shared) {
  Result<std::unique_ptr<render::Renderer>> renderer = render::Renderer::create(work.settings);
  if (!renderer) return renderer;
  if (Status s = (*renderer)->load(*work.input, *work.textures); !s) return s.error();
  if (job == 0) {
    std::lock_guard lock(shared.mutex);
    shared.report.renderer = (*renderer)->device_description();
    shared.report.samples = (*renderer)->samples();
    shared.report.warnings = (*renderer)->warnings();
  }
  return renderer;
}

// Frame k of the list: drawn, read back, written.
// `image` is the job's, reused from frame to frame.
Status render_one(const FrameJobs& work, render::Renderer& renderer, std::size_t k, Shared& shared,
                  FrameImage& image) {
  SteadyTime start = now();
  if (Status s = renderer.render_into(work.frames[k], work.camera, image); !s) return s;
  const double render_ms = ms_since(start);
  image.software = work.software;
  start = now();
  if (Status s = write_frame(work, image, work.pattern.format(work.frames[k])); !s) return s;
  std::lock_guard lock(shared.mutex);
  shared.report.render_ms += render_ms;
  shared.report.write_ms += ms_since(start);
  if (work.on_frame) work.on_frame(++shared.done);
  return {};
}

// One job: its own renderer, then frames job, job + N, job + 2N, ...
void run_job(const FrameJobs& work, unsigned job, Shared& shared) {
  Result<std::unique_ptr<render::Renderer>> renderer = start_renderer(work, job, shared);
  if (!renderer) return shared.fail(job, renderer.error());
  FrameImage image;
  for (std::size_t k = job; k < work.frames.size(); k += work.jobs) {
    if (shared.stopped_before(k)) return;
    if (Status s = render_one(work, **renderer, k, shared, image); !s) return shared.fail(k, s.error());
  }
}

}  // namespace

JobPlan plan_jobs(unsigned threads, unsigned jobs, std::size_t frames) {
  const unsigned budget = threads == 0 ? hardware_threads() : threads;
  JobPlan plan;
  // Asked for, or one job for every two threads of the budget: measured on llvmpipe,
  // a job keeps about two threads busy (its own setup thread and the fill).
  plan.jobs = jobs != 0 ? jobs : std::max(1u, budget / 2);
  plan.jobs = static_cast<unsigned>(std::max<std::size_t>(1, std::min<std::size_t>(plan.jobs, frames)));
  plan.raster_threads = std::max(1u, budget / plan.jobs);
  return plan;
}

// llvmpipe reads LP_NUM_THREADS when a context is made. A value the user set wins.
void share_rasteriser_threads(unsigned threads) {
  if (threads == 0 || std::getenv("LP_NUM_THREADS")) return;
  ::setenv("LP_NUM_THREADS", std::to_string(threads).c_str(), 0);
}

std::string png_path_for(const std::string& exr_path) {
  return exr_path.substr(0, exr_path.size() - 4) + ".png";  // the pattern ends in .exr (checked)
}

Result<FrameJobsReport> render_frame_jobs(const FrameJobs& work) {
  Shared shared;
  const unsigned jobs = std::max(1u, std::min<unsigned>(work.jobs, unsigned(work.frames.size())));
  FrameJobs plan = work;
  plan.jobs = jobs;
  // A PNG preview needs the colour even when --aov leaves it out of the EXR.
  plan.settings.color = work.aovs.rgba || work.png;
  plan.settings.depth = work.aovs.z;
  plan.settings.normal = work.aovs.n;
  plan.settings.position = work.aovs.p;
  plan.settings.id = work.aovs.id;
  share_rasteriser_threads(work.raster_threads);
  if (jobs == 1) {
    run_job(plan, 0, shared);  // no thread: the GL context stays on the main thread
  } else {
    std::vector<std::thread> threads;
    // Jobs are threads of their own, not pool tasks: each owns a GL context, which is
    // bound to the thread that made it current. An exception must not leave a thread
    // (that would end the process unreported).
    auto guarded = [&](unsigned j) {
      Status s = guard("", "rendering", [&]() -> Status { return run_job(plan, j, shared), Status(); });
      if (!s) shared.fail(j, s.error());
    };
    for (unsigned j = 0; j < jobs; ++j) threads.emplace_back(guarded, j);
    for (std::thread& t : threads) t.join();
  }
  if (shared.first_error) return shared.first_error->second;
  return shared.report;
}

}  // namespace shardkit::cli
