// The parallel layer's contract (shardkit/parallel.h): every index once, blocks fixed by
// the count, the first exception reaching the caller. The TSan build (make tsan) runs
// these with real worker threads.
#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <vector>

#include "shardkit/parallel.h"

using namespace shardkit;

TEST(Parallel, ForEachCallsEveryIndexOnce) {
  for (unsigned threads : {1u, 2u, 3u, 8u}) {
    std::vector<int> calls(10007, 0);
    Parallel(threads).for_each(calls.size(), [&](std::size_t i) { calls[i] += 1; });  // own slot: no race
    for (std::size_t i = 0; i < calls.size(); ++i) ASSERT_EQ(calls[i], 1) << i << ", " << threads << " threads";
  }
}

TEST(Parallel, BlocksDependOnTheCountOnly) {
  for (unsigned threads : {1u, 2u, 8u}) {
    std::vector<std::pair<std::size_t, std::size_t>> blocks(4);
    Parallel(threads).for_blocks(7000, 2048, [&](std::size_t begin, std::size_t end) {
      blocks[begin / 2048] = {begin, end};
    });
    const std::vector<std::pair<std::size_t, std::size_t>> expected{{0, 2048}, {2048, 4096}, {4096, 6144}, {6144, 7000}};
    EXPECT_EQ(blocks, expected) << threads << " threads";
  }
}

TEST(Parallel, NestedLoopsFinish) {
  std::vector<std::atomic<int>> sums(64);
  Parallel outer(3);
  outer.for_each(sums.size(), [&](std::size_t i) {
    Parallel(2).for_each(100, [&](std::size_t j) { sums[i].fetch_add(static_cast<int>(j)); });
  });
  for (const auto& s : sums) EXPECT_EQ(s.load(), 4950);
}

TEST(Parallel, TheFirstExceptionReachesTheCaller) {
  EXPECT_THROW(Parallel(4).for_each(1000, [](std::size_t i) {
    if (i == 500) throw std::runtime_error("job 500");
  }), std::runtime_error);
}

TEST(Parallel, ZeroThreadsMeansEveryHardwareThread) {
  EXPECT_EQ(Parallel(0).threads(), hardware_threads());
  EXPECT_GE(hardware_threads(), 1u);
}
