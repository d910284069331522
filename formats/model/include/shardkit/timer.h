// Wall-clock timing for reports and --verbose. Times never reach an output file's
// bytes: they go to the report, stderr or a benchmark.
#pragma once

#include <chrono>

namespace shardkit {

using SteadyTime = std::chrono::steady_clock::time_point;

[[nodiscard]] inline SteadyTime now() { return std::chrono::steady_clock::now(); }

[[nodiscard]] inline double ms_since(SteadyTime start) {
  return std::chrono::duration<double, std::milli>(now() - start).count();
}

}  // namespace shardkit
