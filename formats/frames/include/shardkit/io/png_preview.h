// An 8-bit sRGB PNG of a frame's colour, for looking at renders without an EXR viewer.
//
// The PNG has straight (not premultiplied) alpha, as PNG defines: each pixel's RGB is
// divided by its alpha (0 where alpha is 0), clamped to [0, 1], encoded with the
// standard sRGB transfer function (IEC 61966-2-1) and rounded to 8 bits; alpha is
// clamped and rounded linearly. So the preview composites in a viewer like the EXR
// does in a compositor. NaN reads as 0. The same frame always gives the same bytes.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "shardkit/image.h"
#include "shardkit/io/output_set.h"
#include "shardkit/result.h"

namespace shardkit::io {

// Internal error when the frame has no rgba or its size does not match.
Result<std::vector<std::uint8_t>> encode_png_preview(const FrameImage& image);

// Writes whole or not at all.
Status write_png_preview(const FrameImage& image, const std::string& path);
// The same as one file of a set: nothing reaches `path` before outputs.commit().
Status write_png_preview(const FrameImage& image, const std::string& path, OutputSet& outputs);

// The 8-bit sRGB value of a linear value in [0, 1] (exposed for tests).
std::uint8_t linear_to_srgb8(double linear);
// The same value from a table of where it steps up, as the preview converts (exposed
// for tests).
std::uint8_t table_srgb8(double linear);

}  // namespace shardkit::io
