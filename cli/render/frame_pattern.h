// Frame selection and output file names for render: `--frames A-B[:STEP]` and the
// printf-style output pattern (`%d`, `%04d`, or `####` for `%04d`). Pure string
// work, no files, so the rules are testable and the same in every process.
#pragma once

#include <string>
#include <vector>

#include "shardkit/result.h"

namespace shardkit::cli {

// `--frames` as typed; resolved against the animation once the scene is read.
struct FrameRange {
  bool given = false;  // false: every frame of the animation
  int first = 0, last = 0, step = 1;
  std::string text;    // what the user typed, for messages
};

// "A-B", "A-B:STEP" or "A"; A <= B, STEP >= 1.
Result<FrameRange> parse_frame_range(const std::string& text);

// The frame numbers to render, ascending. `animation_frames` is Track::frames; 0
// means a static file, whose only frame is 0. A frame outside the animation is an
// input error that names the valid range.
Result<std::vector<int>> select_frames(const FrameRange& range, int animation_frames);

// An output pattern split around its one frame field.
struct FramePattern {
  std::string prefix, suffix;  // literal text ("%%" already turned into "%")
  bool has_field = false;
  int width = 0;               // zero-padded width, 0 = as many digits as needed
  std::string format(int frame) const;
};

// Accepts at most one frame field: %d, %0Nd, or a run of N '#' (= %0Nd); "%%" is a
// literal '%'. Space padding (%4d) is refused: names with spaces sort badly.
Result<FramePattern> parse_frame_pattern(const std::string& text);

}  // namespace shardkit::cli
