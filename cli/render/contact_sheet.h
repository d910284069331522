// render --contact-sheet: every rendered frame's colour, shrunk, in one PNG, in the
// order of the frame list, left to right and top to bottom.
#pragma once

#include <string>
#include <vector>

#include "shardkit/image.h"
#include "shardkit/result.h"

namespace shardkit::cli {

// Thumbnails are the frame shrunk by a whole factor, the smallest that makes them at
// most kSheetTileWidth pixels wide: each thumbnail pixel is the mean of a factor x
// factor box of the frame's (premultiplied, linear) colour.
inline constexpr int kSheetTileWidth = 320;
[[nodiscard]] int sheet_factor(int frame_width);

// One frame's thumbnail: rgba of (width / factor) x (height / factor) pixels, rounded
// up (the boxes at the right and bottom edges average what they hold).
struct Thumbnail {
  int width = 0, height = 0;
  std::vector<float> rgba;
};
[[nodiscard]] Thumbnail thumbnail_of(const FrameImage& frame, int factor);

// The sheet: `columns` tiles a row (0: the smallest count that makes it at least as
// wide as tall in tiles, ceil(sqrt(n))), no gaps, transparent where a row is short.
[[nodiscard]] FrameImage contact_sheet(const std::vector<Thumbnail>& tiles, int columns);

// Writes the sheet as an 8-bit sRGB PNG (io/png_preview.h), whole or not at all.
[[nodiscard]] Status write_contact_sheet(const std::vector<Thumbnail>& tiles, int columns, const std::string& path);

}  // namespace shardkit::cli
