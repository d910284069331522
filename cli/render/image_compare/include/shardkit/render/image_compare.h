// Comparing two rendered frames channel by channel, for golden-image tests and the
// render tool's check mode. It is computation on frames, not a file format, so it
// lives with render rather than in formats/.
//
// Channels are named as in the EXR file (shardkit/io/exr.h): R, G, B, A, Z, N.X, N.Y,
// N.Z, id, in that order, for the arrays both images have. Per pixel, the difference
// of two values is |a - b|, except: equal values (including +inf and +inf, the
// background depth, and NaN and NaN) differ by 0, and a NaN or infinity against any
// other value differs by +inf. For id the difference is 0 (equal) or 1 (not).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "shardkit/image.h"
#include "shardkit/result.h"

namespace shardkit::render {

struct ChannelDiff {
  std::string channel;
  double rmse = 0;                   // sqrt(mean of squared differences over all pixels)
  double max_abs = 0;                // largest difference
  std::size_t differing_pixels = 0;  // pixels whose difference is not 0
};

// Input errors: different sizes ("image sizes differ: 4x3 vs 4x2"), or a channel that
// one image has and the other lacks ("channel Z is in the first image only").
Result<std::vector<ChannelDiff>> compare_images(const FrameImage& a, const FrameImage& b);

// The per-pixel differences of the channels both have, as an image of a's size:
// rgba, depth and normal hold the differences, id holds 0 / 1. Images of different
// sizes give an empty image (width and height 0). frame is a's; matrices are a's.
FrameImage difference_image(const FrameImage& a, const FrameImage& b);

}  // namespace shardkit::render
