// A fixed set of threads made once per Simulation (not per step) that run one
// function on every thread and wait for all of them: the engine's only parallelism.
// Work is split by index ranges decided up front, never by who finishes first, so
// results do not depend on timing.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace shardkit::sim::detail {

class WorkerPool {
 public:
  explicit WorkerPool(unsigned threads);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  unsigned size() const { return static_cast<unsigned>(workers_.size()) + 1; }
  // Calls f(k) for every k in [0, size()); k = 0 on the calling thread. f must not throw.
  void run(const std::function<void(unsigned)>& f);
  // Splits [0, n) into size() contiguous ranges and calls f(begin, end) for each
  // (on one thread when n < min_parallel).
  void for_range(std::size_t n, std::size_t min_parallel, const std::function<void(std::size_t, std::size_t)>& f);

 private:
  void work(unsigned k);

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  const std::function<void(unsigned)>* job_ = nullptr;
  std::uint64_t generation_ = 0;
  unsigned pending_ = 0;
  bool stop_ = false;
};

}  // namespace shardkit::sim::detail
