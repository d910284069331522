// A progress bar on stderr: drawn only when stderr is a terminal, and only once the
// work has run for a second, so quick runs and pipelines stay silent.
#pragma once

#include <chrono>
#include <string>

namespace shardkit::cli {

class ProgressBar {
 public:
  ProgressBar(std::string label, bool allowed);
  ~ProgressBar();
  void update(double fraction);  // 0..1
  void finish();

 private:
  std::string label_;
  bool enabled_;
  bool drawn_ = false;
  int last_percent_ = -1;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace shardkit::cli
