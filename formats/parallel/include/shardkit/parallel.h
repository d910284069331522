// The project's one parallel layer: oneTBB behind a small interface, so no TBB type
// reaches a public header and every library splits work the same way.
//
// Determinism: work is split into blocks fixed by the input size (never by the
// thread count or by timing), each block writes only its own slots, and whatever
// combines blocks does so in block order afterwards. The thread count then changes
// only how fast a result comes, never its bits.
#pragma once

#include <cstddef>
#include <functional>
#include <vector>

namespace shardkit {

// The number of threads `--threads 0` means: every hardware thread.
[[nodiscard]] unsigned hardware_threads();

class Parallel {
 public:
  // threads: 0 = every hardware thread, 1 = the calling thread only.
  explicit Parallel(unsigned threads = 0);

  [[nodiscard]] unsigned threads() const { return threads_; }

  // Calls job(i) once for every i in [0, count), on any thread, in any order. An
  // exception thrown by a job reaches the caller (the first one; the rest are dropped).
  void for_each(std::size_t count, const std::function<void(std::size_t)>& job) const;

  // Cuts [0, count) into blocks of `block` items (the last may be shorter) and calls
  // job(begin, end) once per block. The cuts depend on count and block only.
  void for_blocks(std::size_t count, std::size_t block,
                  const std::function<void(std::size_t begin, std::size_t end)>& job) const;

  struct Arena;  // TBB's arena, defined in parallel.cpp

 private:
  unsigned threads_;
  Arena* arena_ = nullptr;  // the process's arena of threads_ threads; null for 1
};

// One result per block of `block` items (job(begin, end) for each), in block order,
// for the caller to combine in that order: a sum of block sums then has the same
// bits for any thread count, and for up to one block is the plain running sum.
template <class T, class Job>
[[nodiscard]] std::vector<T> block_results(const Parallel& parallel, std::size_t count, std::size_t block, Job job) {
  std::vector<T> out((count + block - 1) / block);
  parallel.for_blocks(count, block, [&](std::size_t begin, std::size_t end) { out[begin / block] = job(begin, end); });
  return out;
}

}  // namespace shardkit
