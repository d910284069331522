#include "render_jobs.h"

#include <condition_variable>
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
  if (!work.aovs.v) image.motion.clear();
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

// A job's EXR stage: frame k is encoded and written on this thread while the job
// renders the next one. Two images take turns (one being written, one being drawn
// into), so their memory is reused and a frame waits for one write at most.
class FrameWriter {
 public:
  FrameWriter(const FrameJobs& work, Shared& shared) : work_(work), shared_(shared), thread_([this] { loop(); }) {}
  ~FrameWriter() {
    {
      std::lock_guard lock(mutex_);
      closing_ = true;
    }
    changed_.notify_all();
    thread_.join();
  }
  FrameWriter(const FrameWriter&) = delete;
  FrameWriter& operator=(const FrameWriter&) = delete;

  // Hands over frame k's image, once the write before it is done, and gives back that
  // written image for the next frame to be drawn into.
  void submit(std::size_t k, FrameImage& image) {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [this] { return !pending_; });
    std::swap(queued_, image);
    index_ = k;
    pending_ = true;
    changed_.notify_all();
  }

 private:
  // While pending_, the frame in queued_ is the writer's alone: submit waits for the
  // write to finish before it touches queued_ again.
  void loop() {
    std::unique_lock lock(mutex_);
    for (;;) {
      changed_.wait(lock, [this] { return pending_ || closing_; });
      if (!pending_) return;
      const std::size_t k = index_;
      lock.unlock();
      write(k);
      lock.lock();
      pending_ = false;
      changed_.notify_all();
    }
  }

  void write(std::size_t k) {
    const SteadyTime start = now();
    if (work_.sheet_factor > 0) {
      Thumbnail t = thumbnail_of(queued_, work_.sheet_factor);
      std::lock_guard lock(shared_.mutex);
      shared_.report.thumbnails[k] = std::move(t);
    }
    // An exception must not leave the thread (that would end the process unreported).
    Status s = guard("", "writing", [&] { return write_frame(work_, queued_, work_.pattern.format(work_.frames[k])); });
    if (!s) return shared_.fail(k, s.error());
    std::lock_guard lock(shared_.mutex);
    shared_.report.write_ms += ms_since(start);
    if (work_.on_frame) work_.on_frame(++shared_.done);
  }

  const FrameJobs& work_;
  Shared& shared_;
  std::mutex mutex_;
  std::condition_variable changed_;
  FrameImage queued_;
  std::size_t index_ = 0;
  bool pending_ = false, closing_ = false;
  std::thread thread_;  // last: it starts once the members it uses exist
};

// Frame k of the list, drawn and read back into `image` (the job's, reused from
// frame to frame), then handed to the writer.
Status render_one(const FrameJobs& work, render::Renderer& renderer, std::size_t k, Shared& shared,
                  FrameImage& image, FrameWriter& writer) {
  const SteadyTime start = now();
  const int frame = work.frames[k];
  const std::vector<render::Camera>& path = work.frame_cameras;
  const render::CameraMotion* motion = nullptr;
  render::CameraMotion around;
  if (!path.empty()) {
    const std::size_t f = std::min(std::size_t(frame), path.size() - 1);
    around = {path[f > 0 ? f - 1 : 0], path[std::min(f + 1, path.size() - 1)]};
    motion = &around;
  }
  const render::Camera& camera = path.empty() ? work.camera : path[std::min(std::size_t(frame), path.size() - 1)];
  if (Status s = renderer.render_into(frame, camera, image, motion); !s) return s;
  image.software = work.software;
  {
    std::lock_guard lock(shared.mutex);
    shared.report.render_ms += ms_since(start);
  }
  writer.submit(k, image);
  return {};
}

// One job: its own renderer and writer, then frames job, job + N, job + 2N, ...
void run_job(const FrameJobs& work, unsigned job, Shared& shared) {
  Result<std::unique_ptr<render::Renderer>> renderer = start_renderer(work, job, shared);
  if (!renderer) return shared.fail(job, renderer.error());
  FrameWriter writer(work, shared);
  FrameImage image;
  for (std::size_t k = job; k < work.frames.size(); k += work.jobs) {
    if (shared.stopped_before(k)) return;
    if (Status s = render_one(work, **renderer, k, shared, image, writer); !s) return shared.fail(k, s.error());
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
  // A PNG preview or a contact sheet needs the colour even when --aov leaves it out
  // of the EXR.
  plan.settings.color = work.aovs.rgba || work.png || work.sheet_factor > 0;
  if (work.sheet_factor > 0) shared.report.thumbnails.resize(work.frames.size());
  plan.settings.depth = work.aovs.z;
  plan.settings.normal = work.aovs.n;
  plan.settings.position = work.aovs.p;
  plan.settings.vectors = work.aovs.v;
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
