#include "worker_pool.h"

namespace shardkit::sim::detail {

WorkerPool::WorkerPool(unsigned threads) {
  for (unsigned k = 1; k < threads; ++k) workers_.emplace_back([this, k] { work(k); });
}

WorkerPool::~WorkerPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  for (std::thread& t : workers_) t.join();
}

void WorkerPool::work(unsigned k) {
  std::uint64_t seen = 0;
  for (;;) {
    const std::function<void(unsigned)>* job;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
      job = job_;
    }
    (*job)(k);
    std::lock_guard<std::mutex> lock(mutex_);
    if (--pending_ == 0) done_.notify_one();
  }
}

void WorkerPool::run(const std::function<void(unsigned)>& f) {
  if (workers_.empty()) {
    f(0);
    return;
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    job_ = &f;
    pending_ = static_cast<unsigned>(workers_.size());
    ++generation_;
  }
  wake_.notify_all();
  f(0);
  std::unique_lock<std::mutex> lock(mutex_);
  done_.wait(lock, [&] { return pending_ == 0; });
}

void WorkerPool::for_range(std::size_t n, std::size_t min_parallel,
                           const std::function<void(std::size_t, std::size_t)>& f) {
  if (n < min_parallel || size() == 1) {
    f(0, n);
    return;
  }
  std::size_t parts = size();
  run([&](unsigned k) { f(n * k / parts, n * (k + 1) / parts); });
}

}  // namespace shardkit::sim::detail
