#include "frame_pattern.h"

#include <charconv>
#include <cstdio>

namespace shardkit::cli {
namespace {

// A whole non-negative int, or -1.
int to_int(const std::string& s) {
  int v = 0;
  auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  return ec == std::errc() && ptr == s.data() + s.size() && !s.empty() && v >= 0 ? v : -1;
}

Error range_error(const std::string& text) {
  return input_error("--frames: '" + text + "' is not A-B or A-B:STEP (whole frame numbers, A <= B, STEP >= 1)");
}

std::string valid_range(int animation_frames) {
  if (animation_frames <= 0) return "a static scene has frame 0 only";
  return "the animation has frames 0-" + std::to_string(animation_frames - 1);
}

// Reads "%d" or "%0Nd" at text[i] (text[i] == '%'); returns the width and moves i
// past it, or -1 when the directive is not one render accepts.
int read_directive(const std::string& text, std::size_t& i) {
  std::size_t j = i + 1;
  if (j < text.size() && text[j] == 'd') return i = j + 1, 0;
  if (j >= text.size() || text[j] != '0') return -1;
  std::size_t digits = j + 1;
  while (digits < text.size() && text[digits] >= '0' && text[digits] <= '9') ++digits;
  if (digits == j + 1 || digits >= text.size() || text[digits] != 'd') return -1;
  int width = to_int(text.substr(j + 1, digits - j - 1));
  if (width < 1 || width > 9) return -1;
  i = digits + 1;
  return width;
}

}  // namespace

Result<FrameRange> parse_frame_range(const std::string& text) {
  FrameRange r;
  r.given = true;
  r.text = text;
  std::string span = text;
  if (auto colon = text.find(':'); colon != std::string::npos) {
    span = text.substr(0, colon);
    r.step = to_int(text.substr(colon + 1));
    if (r.step < 1) return range_error(text);
  }
  auto dash = span.find('-');
  r.first = to_int(span.substr(0, dash));
  r.last = dash == std::string::npos ? r.first : to_int(span.substr(dash + 1));
  if (r.first < 0 || r.last < r.first) return range_error(text);
  return r;
}

Result<std::vector<int>> select_frames(const FrameRange& range, int animation_frames) {
  const int last_valid = animation_frames > 0 ? animation_frames - 1 : 0;
  if (!range.given) {
    std::vector<int> all;
    for (int f = 0; f <= last_valid; ++f) all.push_back(f);
    return all;
  }
  if (range.last > last_valid)
    return input_error("--frames " + range.text + ": frame " + std::to_string(range.last) +
                       " is outside the animation (" + valid_range(animation_frames) + ")");
  std::vector<int> frames;
  for (int f = range.first; f <= range.last; f += range.step) frames.push_back(f);
  return frames;
}

std::string FramePattern::format(int frame) const {
  if (!has_field) return prefix + suffix;
  char digits[32];
  std::snprintf(digits, sizeof digits, "%0*d", width, frame);
  return prefix + digits + suffix;
}

Result<FramePattern> parse_frame_pattern(const std::string& text) {
  FramePattern p;
  std::string* literal = &p.prefix;
  auto field = [&](int width) -> Status {
    if (p.has_field) return input_error("-o " + text + ": more than one frame field");
    p.has_field = true;
    p.width = width;
    literal = &p.suffix;
    return {};
  };
  for (std::size_t i = 0; i < text.size();) {
    if (text.compare(i, 2, "%%") == 0) {
      *literal += '%';
      i += 2;
    } else if (text[i] == '%') {
      int width = read_directive(text, i);
      if (width < 0) return input_error("-o " + text + ": the frame field must be %d, %0Nd (N 1-9) or ####");
      if (Status s = field(width); !s) return s.error();
    } else if (text[i] == '#') {
      std::size_t run = text.find_first_not_of('#', i);
      if (run == std::string::npos) run = text.size();
      if (Status s = field(int(run - i)); !s) return s.error();
      i = run;
    } else {
      *literal += text[i++];
    }
  }
  return p;
}

}  // namespace shardkit::cli
