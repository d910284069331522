#include "progress_bar.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace shardkit::cli {

ProgressBar::ProgressBar(std::string label, bool allowed)
    : label_(std::move(label)), enabled_(allowed && ::isatty(STDERR_FILENO)),
      start_(now()) {}

ProgressBar::~ProgressBar() { finish(); }

void ProgressBar::stage(std::string name) {
  stage_ = std::move(name);
  last_percent_ = -1;
  if (drawn_) update(0);
}

void ProgressBar::update(double fraction) {
  if (!enabled_) return;
  if (!drawn_ && ms_since(start_) < 1000) return;  // quick work stays silent
  int percent = static_cast<int>(std::clamp(fraction, 0.0, 1.0) * 100);
  if (percent == last_percent_) return;
  last_percent_ = percent;
  constexpr int kWidth = 30;
  std::string bar(kWidth * percent / 100, '#');
  bar.resize(kWidth, '.');
  const std::string title = stage_.empty() ? label_ : label_ + ": " + stage_;
  std::fprintf(stderr, "\r\033[K%s [%s] %3d%%", title.c_str(), bar.c_str(), percent);
  std::fflush(stderr);
  drawn_ = true;
}

void ProgressBar::finish() {
  if (!drawn_) return;
  std::fprintf(stderr, "\r\033[K");  // clear the line
  std::fflush(stderr);
  drawn_ = false;
}

}  // namespace shardkit::cli
