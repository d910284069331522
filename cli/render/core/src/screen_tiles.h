// Which screen tiles the parts may cover in one frame, worked out on the CPU from
// the projected triangles' bounding boxes, so that the shading passes run on those
// tiles only. llvmpipe runs every instruction of a fragment shader for every pixel
// it rasterises (both sides of each branch), so pixels known to be background must
// not be rasterised at all.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "shardkit/vec.h"

namespace shardkit::render {

inline constexpr int kTileSize = 16;  // pixels a side

// The triangles as the GPU draws them, kept on the CPU: part-local positions and
// the part of each vertex, three indices a triangle.
struct ScreenGeometry {
  std::vector<std::array<float, 3>> positions;
  std::vector<std::uint32_t> vertex_part;
  std::vector<std::uint32_t> indices;
};

// A rectangle of framebuffer pixels, [x0, x1) x [y0, y1); empty when x0 >= x1.
struct PixelRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool empty() const { return x0 >= x1 || y0 >= y1; }
};

struct TileCover {
  // The tiles to shade, as triangles in clip coordinates (x, y pairs) of the
  // framebuffer: the tiles of each tile row that some triangle's projected bounding
  // box touches, runs of them merged into one rectangle.
  std::vector<float> triangles;
  PixelRect bounds;  // of those tiles, clamped to the framebuffer
};

// Rectangle r of a width x height framebuffer as two triangles in clip coordinates
// (x, y pairs), the form TileCover::triangles has.
std::vector<float> rect_triangles(const PixelRect& r, int width, int height);

// `view_projection` is the one the geometry pass draws with, models[p] part p's
// column-major model matrix. Conservative: a triangle that crosses the near plane
// marks the whole screen.
TileCover covered_tiles(const ScreenGeometry& geometry, const std::vector<std::array<float, 16>>& models,
                        const Mat4& view_projection, int width, int height);

}  // namespace shardkit::render
