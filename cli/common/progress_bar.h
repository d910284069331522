// A progress bar on stderr: drawn only when stderr is a terminal, and only once the
// work has run for a second, so quick runs and pipelines stay silent. It names the
// stage it measures ("fracture: cutting [####....]  40%"), and each stage starts at 0.
#pragma once

#include <string>

#include "shardkit/timer.h"

namespace shardkit::cli {

class ProgressBar {
 public:
  ProgressBar(std::string label, bool allowed);
  ~ProgressBar();
  void stage(std::string name);  // a new stage: its name, and the bar back at 0
  void update(double fraction);   // 0..1 of the current stage
  void finish();

 private:
  std::string label_, stage_;
  bool enabled_;
  bool drawn_ = false;
  int last_percent_ = -1;
  SteadyTime start_;
};

}  // namespace shardkit::cli
