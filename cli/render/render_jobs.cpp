#include "render_jobs.h"

#include <chrono>
#include <mutex>
#include <optional>
#include <thread>

#include "shardkit/io/exr.h"
#include "shardkit/io/png_preview.h"

namespace shardkit::cli {
namespace {

double ms_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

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

// The AOVs the user left out are dropped before writing, so the EXR lacks them.
void keep_selected(FrameImage& image, const AovSelection& aovs) {
  if (!aovs.rgba) image.rgba.clear();
  if (!aovs.z) image.depth.clear();
  if (!aovs.n) image.normal.clear();
  if (!aovs.id) image.id.clear();
}

Status write_frame(const FrameJobs& work, FrameImage& image, const std::string& path) {
  if (work.png && !image.rgba.empty())
    if (Status s = io::write_png_preview(image, png_path_for(path)); !s) return s;
  keep_selected(image, work.aovs);
  return io::write_exr(image, path);
}

// One job: its own renderer, then frames job, job + N, job + 2N, ...
void run_job(const FrameJobs& work, unsigned job, Shared& shared) {
  Result<std::unique_ptr<render::Renderer>> renderer = render::Renderer::create(work.settings);
  if (!renderer) return shared.fail(job, renderer.error());
  if (Status s = (*renderer)->load(*work.input, *work.textures); !s) return shared.fail(job, s.error());
  if (job == 0) {
    std::lock_guard lock(shared.mutex);
    shared.report.renderer = (*renderer)->device_description();
    shared.report.samples = (*renderer)->samples();
    shared.report.warnings = (*renderer)->warnings();
  }
  for (std::size_t k = job; k < work.frames.size(); k += work.jobs) {
    if (shared.stopped_before(k)) return;
    auto start = std::chrono::steady_clock::now();
    Result<FrameImage> image = (*renderer)->render(work.frames[k], work.camera);
    if (!image) return shared.fail(k, image.error());
    double render_ms = ms_since(start);
    image->software = work.software;
    start = std::chrono::steady_clock::now();
    if (Status s = write_frame(work, *image, work.pattern.format(work.frames[k])); !s) return shared.fail(k, s.error());
    std::lock_guard lock(shared.mutex);
    shared.report.render_ms += render_ms;
    shared.report.write_ms += ms_since(start);
    if (work.on_frame) work.on_frame(++shared.done);
  }
}

}  // namespace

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
  plan.settings.id = work.aovs.id;
  if (jobs == 1) {
    run_job(plan, 0, shared);  // no thread: the GL context stays on the main thread
  } else {
    std::vector<std::thread> threads;
    for (unsigned j = 0; j < jobs; ++j) threads.emplace_back([&, j] { run_job(plan, j, shared); });
    for (std::thread& t : threads) t.join();
  }
  if (shared.first_error) return shared.first_error->second;
  return shared.report;
}

}  // namespace shardkit::cli
