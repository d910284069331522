#include "screen_tiles.h"

#include <algorithm>
#include <cmath>

#include "shardkit/rotation.h"

namespace shardkit::render {
namespace {

// A vertex in framebuffer pixels, or behind: too near the eye to project.
struct Projected {
  float x = 0, y = 0;
  bool behind = false;
};

// Part p's model-view-projection, column-major, in float (what the GPU uses).
std::vector<std::array<float, 16>> part_transforms(const std::vector<std::array<float, 16>>& models,
                                                   const Mat4& view_projection) {
  std::vector<std::array<float, 16>> out(models.size());
  for (std::size_t p = 0; p < models.size(); ++p) {
    Mat4 model;  // float to double is exact, as the promotion in the product was
    std::copy(models[p].begin(), models[p].end(), model.begin());
    const Mat4 mvp = multiply(view_projection, model);
    std::transform(mvp.begin(), mvp.end(), out[p].begin(), [](double v) { return float(v); });
  }
  return out;
}

std::vector<Projected> project(const ScreenGeometry& g, const std::vector<std::array<float, 16>>& mvp, int width,
                               int height) {
  std::vector<Projected> out(g.positions.size());
  for (std::size_t v = 0; v < g.positions.size(); ++v) {
    const std::uint32_t part = g.vertex_part[v];
    if (part >= mvp.size()) {
      out[v].behind = true;
      continue;
    }
    const std::array<float, 16>& m = mvp[part];
    const auto& p = g.positions[v];
    float clip[4];
    for (int r = 0; r < 4; ++r) clip[r] = m[r] * p[0] + m[4 + r] * p[1] + m[8 + r] * p[2] + m[12 + r];
    // Points this near the eye plane project far off screen or flip: treat the
    // triangle as covering everything.
    if (!(clip[3] > 1e-6f * (std::abs(clip[0]) + std::abs(clip[1]) + 1e-30f))) {
      out[v].behind = true;
      continue;
    }
    out[v].x = (clip[0] / clip[3] + 1) * 0.5f * float(width);
    out[v].y = (clip[1] / clip[3] + 1) * 0.5f * float(height);
  }
  return out;
}

// Pixels [x0, x1) x [y0, y1) as two clip-space triangles onto `out`.
void append_rect(std::vector<float>& out, int x0, int y0, int x1, int y1, int width, int height) {
  const auto clip_x = [&](int px) { return float(std::min(px, width)) / float(width) * 2.0f - 1.0f; };
  const auto clip_y = [&](int py) { return float(std::min(py, height)) / float(height) * 2.0f - 1.0f; };
  const float cx0 = clip_x(x0), cx1 = clip_x(x1), cy0 = clip_y(y0), cy1 = clip_y(y1);
  out.insert(out.end(), {cx0, cy0, cx1, cy0, cx1, cy1, cx0, cy0, cx1, cy1, cx0, cy1});
}

// Each run of marked tiles of a tile row, as two triangles onto `out`.
void append_runs(std::vector<float>& out, const std::vector<std::uint8_t>& marked, int tiles_x, int tiles_y,
                 int width, int height) {
  for (int y = 0; y < tiles_y; ++y)
    for (int x = 0; x < tiles_x;) {
      auto is_marked = [&](int tx) { return marked[std::size_t(y) * std::size_t(tiles_x) + std::size_t(tx)] != 0; };
      if (!is_marked(x)) {
        ++x;
        continue;
      }
      int end = x;
      while (end < tiles_x && is_marked(end)) ++end;
      append_rect(out, x * kTileSize, y * kTileSize, end * kTileSize, (y + 1) * kTileSize, width, height);
      x = end;
    }
}

}  // namespace

std::vector<float> rect_triangles(const PixelRect& r, int width, int height) {
  std::vector<float> out;
  if (!r.empty()) append_rect(out, r.x0, r.y0, r.x1, r.y1, width, height);
  return out;
}

TileCover covered_tiles(const ScreenGeometry& geometry, const std::vector<std::array<float, 16>>& models,
                        const Mat4& view_projection, int width, int height) {
  const int tiles_x = (width + kTileSize - 1) / kTileSize, tiles_y = (height + kTileSize - 1) / kTileSize;
  std::vector<std::uint8_t> marked(std::size_t(tiles_x) * std::size_t(tiles_y), 0);
  const std::vector<Projected> v = project(geometry, part_transforms(models, view_projection), width, height);
  bool everything = false;
  for (std::size_t i = 0; i + 2 < geometry.indices.size() && !everything; i += 3) {
    const Projected& a = v[geometry.indices[i]];
    const Projected& b = v[geometry.indices[i + 1]];
    const Projected& c = v[geometry.indices[i + 2]];
    if (a.behind || b.behind || c.behind) {
      everything = true;  // clipping would tell more; this is rare and still correct
      break;
    }
    // A pixel of margin: samples sit inside the pixel, and the float maths here and
    // on the GPU round differently.
    const float x0 = std::min({a.x, b.x, c.x}) - 1, x1 = std::max({a.x, b.x, c.x}) + 1;
    const float y0 = std::min({a.y, b.y, c.y}) - 1, y1 = std::max({a.y, b.y, c.y}) + 1;
    if (x1 < 0 || y1 < 0 || x0 >= float(width) || y0 >= float(height)) continue;
    const int tx0 = std::max(0, int(x0) / kTileSize), tx1 = std::min(tiles_x - 1, int(x1) / kTileSize);
    const int ty0 = std::max(0, int(y0) / kTileSize), ty1 = std::min(tiles_y - 1, int(y1) / kTileSize);
    for (int y = ty0; y <= ty1; ++y)
      std::fill(marked.begin() + std::size_t(y) * tiles_x + tx0, marked.begin() + std::size_t(y) * tiles_x + tx1 + 1,
                std::uint8_t(1));
  }
  if (everything) std::fill(marked.begin(), marked.end(), std::uint8_t(1));
  TileCover cover;
  append_runs(cover.triangles, marked, tiles_x, tiles_y, width, height);
  PixelRect& b = cover.bounds;
  b = {width, height, 0, 0};
  for (int y = 0; y < tiles_y; ++y)
    for (int x = 0; x < tiles_x; ++x)
      if (marked[std::size_t(y) * std::size_t(tiles_x) + std::size_t(x)])
        b = {std::min(b.x0, x * kTileSize), std::min(b.y0, y * kTileSize),
             std::max(b.x1, std::min((x + 1) * kTileSize, width)), std::max(b.y1, std::min((y + 1) * kTileSize, height))};
  if (cover.triangles.empty()) b = {};
  return cover;
}

}  // namespace shardkit::render
