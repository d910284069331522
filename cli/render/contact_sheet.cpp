#include "contact_sheet.h"

#include <algorithm>
#include <cmath>

#include "shardkit/io/png_preview.h"

namespace shardkit::cli {

int sheet_factor(int frame_width) { return std::max(1, (frame_width + kSheetTileWidth - 1) / kSheetTileWidth); }

Thumbnail thumbnail_of(const FrameImage& frame, int factor) {
  Thumbnail t;
  if (frame.rgba.empty() || factor < 1) return t;
  t.width = (frame.width + factor - 1) / factor;
  t.height = (frame.height + factor - 1) / factor;
  t.rgba.assign(std::size_t(t.width) * std::size_t(t.height) * 4, 0.0f);
  for (int ty = 0; ty < t.height; ++ty)
    for (int tx = 0; tx < t.width; ++tx) {
      double sum[4] = {0, 0, 0, 0};
      int count = 0;
      for (int y = ty * factor; y < std::min(frame.height, (ty + 1) * factor); ++y)
        for (int x = tx * factor; x < std::min(frame.width, (tx + 1) * factor); ++x, ++count)
          for (int c = 0; c < 4; ++c) sum[c] += frame.rgba[(std::size_t(y) * std::size_t(frame.width) + std::size_t(x)) * 4 + std::size_t(c)];
      float* out = &t.rgba[(std::size_t(ty) * std::size_t(t.width) + std::size_t(tx)) * 4];
      for (int c = 0; c < 4; ++c) out[c] = float(sum[c] / count);
    }
  return t;
}

FrameImage contact_sheet(const std::vector<Thumbnail>& tiles, int columns) {
  FrameImage sheet;
  if (tiles.empty()) return sheet;
  const int n = int(tiles.size());
  if (columns <= 0) columns = int(std::ceil(std::sqrt(double(n))));
  columns = std::min(columns, n);
  const int rows = (n + columns - 1) / columns;
  int tw = 0, th = 0;
  for (const Thumbnail& t : tiles) tw = std::max(tw, t.width), th = std::max(th, t.height);
  sheet.width = columns * tw;
  sheet.height = rows * th;
  sheet.rgba.assign(std::size_t(sheet.width) * std::size_t(sheet.height) * 4, 0.0f);
  for (int k = 0; k < n; ++k) {
    const Thumbnail& t = tiles[std::size_t(k)];
    const int x0 = (k % columns) * tw, y0 = (k / columns) * th;
    for (int y = 0; y < t.height; ++y)
      std::copy_n(&t.rgba[std::size_t(y) * std::size_t(t.width) * 4], std::size_t(t.width) * 4,
                  &sheet.rgba[((std::size_t(y0) + std::size_t(y)) * std::size_t(sheet.width) + std::size_t(x0)) * 4]);
  }
  return sheet;
}

Status write_contact_sheet(const std::vector<Thumbnail>& tiles, int columns, const std::string& path) {
  const FrameImage sheet = contact_sheet(tiles, columns);
  if (sheet.rgba.empty()) return internal_error(path + ": the contact sheet has no frames");
  return io::write_png_preview(sheet, path);
}

}  // namespace shardkit::cli
