// Runs independent jobs on up to two threads (the CI machine has two cores). Each
// job writes only its own slot, so the results do not depend on the thread count or
// on timing.
#pragma once

#include <cstddef>
#include <future>

namespace shardkit::fracture::detail {

// threads: 0 means up to two, 1 means the calling thread only.
template <class Job>
void for_each_index(std::size_t count, unsigned threads, Job job) {
  if (threads == 1 || count < 2) {
    for (std::size_t i = 0; i < count; ++i) job(i);
    return;
  }
  // Odd indices on a helper thread, even ones here.
  auto helper = std::async(std::launch::async, [&] {
    for (std::size_t i = 1; i < count; i += 2) job(i);
  });
  for (std::size_t i = 0; i < count; i += 2) job(i);
  helper.get();
}

}  // namespace shardkit::fracture::detail
