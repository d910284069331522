

#include "compare.h"
#include "shardkit/io/exr.h"
#include "shardkit/io/output_paths.h"
#include "shardkit/render/image_compare.h"
#include "tool.h"
#include <cmath>
#include <cstdio>

namespace shardkit::cli {
namespace {

// Pixel i's difference in one channel of a difference_image.
struct ChannelView {
  const float* floats = nullptr;
  const std::uint32_t* ids = nullptr;
  std::size_t stride = 1, offset = 0;
  double at(std::size_t i) const { return floats ? floats[i * stride + offset] : double(ids[i]); }
};

ChannelView view(const FrameImage& diff, const std::string& channel) {
  for (const FloatChannelGroup& g : kFloatChannelGroups)
    for (int c = 0; c < g.components; ++c)
      if (channel == g.names[c]) return {(diff.*g.array).data(), nullptr, std::size_t(g.components), std::size_t(c)};
  return {nullptr, diff.id.data(), 1, 0};
}

// The check: at most max-pixels pixels may differ by more than max-diff, and the
// rmse of the others must be within max-rmse. Leaving the allowed
// outliers out of the rmse is what lets a Z or id edge pixel that flips between a
// part and the background (an infinite difference) pass when the user allows it.
// Returns why the channel fails, or "".
std::string verdict(const FrameImage& diff, const std::string& channel, const ChannelTolerance& t) {
  const ChannelView v = view(diff, channel);
  const std::size_t pixels = std::size_t(diff.width) * std::size_t(diff.height);
  std::size_t outliers = 0;
  double squares = 0;
  for (std::size_t i = 0; i < pixels; ++i) {
    const double d = v.at(i);
    if (d > t.max_diff) ++outliers;
    else squares += d * d;
  }
  const double allowed = t.max_pixels_percent ? t.max_pixels * double(pixels) / 100 : t.max_pixels;
  const double rmse = pixels ? std::sqrt(squares / double(pixels)) : 0;
  char why[160] = "";
  if (double(outliers) > allowed)
    std::snprintf(why, sizeof why, "%zu pixels differ by more than %g (allowed %g)", outliers, t.max_diff, allowed);
  else if (rmse > t.max_rmse)
    std::snprintf(why, sizeof why, "rmse %.6g > %g", rmse, t.max_rmse);
  return why;
}

}  // namespace

int run_compare(const CompareCommand& cmp) {
  if (Status s = io::check_distinct_files({{"--diff", cmp.diff}}, {{"A", cmp.first}, {"B", cmp.second}}); !s)
    return fail(s.error());
  Result<FrameImage> a = io::read_exr(cmp.first);
  if (!a) return fail(a.error());
  Result<FrameImage> b = io::read_exr(cmp.second);
  if (!b) return fail(b.error());
  Result<std::vector<render::ChannelDiff>> diffs = render::compare_images(*a, *b);
  if (!diffs) return fail({diffs.error().kind, cmp.first + " vs " + cmp.second + ": " + diffs.error().message});
  const FrameImage diff = render::difference_image(*a, *b);
  if (!cmp.diff.empty())
    if (Status s = io::write_exr(diff, cmp.diff); !s) return fail(s.error());

  std::string beyond;
  std::printf("%-8s %12s %12s %16s\n", "channel", "rmse", "max_abs", "differing_pixels");
  for (const render::ChannelDiff& d : *diffs) {
    const std::string why = verdict(diff, d.channel, cmp.for_channel(d.channel));
    std::printf("%-8s %12.6g %12.6g %16zu%s\n", d.channel.c_str(), d.rmse, d.max_abs, d.differing_pixels,
                why.empty() ? "" : ("  beyond: " + why).c_str());
    if (!why.empty()) beyond += (beyond.empty() ? "" : ", ") + d.channel;
  }
  if (beyond.empty()) return 0;
  std::fprintf(stderr, "render: %s vs %s: beyond tolerance in %s\n", cmp.first.c_str(), cmp.second.c_str(),
               beyond.c_str());
  return 1;
}

}  // namespace shardkit::cli
