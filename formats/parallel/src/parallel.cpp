#include "shardkit/parallel.h"

#include <algorithm>
#include <map>
#include <memory>
#include <mutex>
#include <optional>

#ifdef SHARDKIT_PARALLEL_STD_THREADS
#include <atomic>
#include <exception>
#include <thread>
#include <vector>

#include <sched.h>
#else
#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#endif

namespace shardkit {

#ifdef SHARDKIT_PARALLEL_STD_THREADS
// The ThreadSanitizer build (make tsan) only. Debian's libtbb is not built with TSan, so
// TSan cannot see the synchronisation inside it and reports TBB's own task handoff as
// races. This backend runs the same jobs on plain std::threads, which TSan sees
// whole, so what it reports is about the jobs: the code that uses this layer. Each
// call starts threads - 1 threads that take indices from one counter with the caller.
unsigned hardware_threads() {
  cpu_set_t set;
  if (sched_getaffinity(0, sizeof set, &set) == 0) return static_cast<unsigned>(std::max(1, CPU_COUNT(&set)));
  return std::max(1u, std::thread::hardware_concurrency());
}

Parallel::Parallel(unsigned threads) : threads_(threads == 0 ? hardware_threads() : threads) {}

void Parallel::for_each(std::size_t count, const std::function<void(std::size_t)>& job) const {
  if (threads_ < 2 || count < 2) {
    for (std::size_t i = 0; i < count; ++i) job(i);
    return;
  }
  std::atomic<std::size_t> next{0};
  std::mutex failure_mutex;
  std::exception_ptr failure;
  auto work = [&] {
    for (std::size_t i; (i = next.fetch_add(1)) < count;) {
      try {
        job(i);
      } catch (...) {
        std::lock_guard lock(failure_mutex);
        if (!failure) failure = std::current_exception();
      }
    }
  };
  std::vector<std::thread> helpers;
  for (unsigned t = 1; t < std::min<std::size_t>(threads_, count); ++t) helpers.emplace_back(work);
  work();
  for (std::thread& helper : helpers) helper.join();
  if (failure) std::rethrow_exception(failure);
}
#else

// An arena per thread count, so a tool's --threads bounds this work without touching
// TBB's process-wide settings (a library may be called from several places). Arenas
// live as long as the process: with one made per call, fracture's one-plane benchmark
// ran about 5 ms slower than with the hand-written pool it replaced; with shared ones
// it runs as fast. Asking for more
// threads than the machine has (tests run --threads 8 on two cores) needs TBB's worker
// limit raised while the arena lives; otherwise TBB warns and runs with fewer.
struct Parallel::Arena {
  explicit Arena(unsigned threads) {
    if (threads > hardware_threads()) allow_more.emplace(tbb::global_control::max_allowed_parallelism, threads);
    arena.initialize(static_cast<int>(threads));
  }
  std::optional<tbb::global_control> allow_more;
  tbb::task_arena arena;  // made lazily, so initialize() can size it
};

namespace {

Parallel::Arena& arena_for(unsigned threads) {
  static std::mutex mutex;
  static std::map<unsigned, std::unique_ptr<Parallel::Arena>> arenas;
  std::lock_guard lock(mutex);
  std::unique_ptr<Parallel::Arena>& slot = arenas[threads];
  if (!slot) slot = std::make_unique<Parallel::Arena>(threads);
  return *slot;
}

}  // namespace

unsigned hardware_threads() {
  // TBB's count honours the process's CPU affinity mask (taskset, cgroups, Slurm).
  return static_cast<unsigned>(std::max(1, tbb::info::default_concurrency()));
}

Parallel::Parallel(unsigned threads) : threads_(threads == 0 ? hardware_threads() : threads) {
  if (threads_ > 1) arena_ = &arena_for(threads_);
}

void Parallel::for_each(std::size_t count, const std::function<void(std::size_t)>& job) const {
  if (!arena_ || count < 2) {
    for (std::size_t i = 0; i < count; ++i) job(i);
    return;
  }
  arena_->arena.execute([&] {
    // One index a task: callers hand in coarse jobs (a part, a side of a cut).
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, count, 1),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                        for (std::size_t i = r.begin(); i != r.end(); ++i) job(i);
                      },
                      tbb::simple_partitioner());
  });
}

#endif

void Parallel::for_blocks(std::size_t count, std::size_t block,
                          const std::function<void(std::size_t, std::size_t)>& job) const {
  block = std::max<std::size_t>(block, 1);
  const std::size_t blocks = (count + block - 1) / block;
  for_each(blocks, [&](std::size_t b) { job(b * block, std::min(count, (b + 1) * block)); });
}

}  // namespace shardkit
