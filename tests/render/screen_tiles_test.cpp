#include "screen_tiles.h"

#include <gtest/gtest.h>

#include <vector>

namespace shardkit::render {
namespace {

constexpr std::array<float, 16> kIdentity{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
const Mat4 kClipIsPosition{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};

ScreenGeometry one_triangle(std::array<float, 3> a, std::array<float, 3> b, std::array<float, 3> c) {
  return ScreenGeometry{{a, b, c}, {0, 0, 0}, {0, 1, 2}};
}

// Marks, per pixel, whether some rectangle of `tiles` (clip-space x, y pairs, two
// triangles each) covers its centre.
std::vector<bool> pixels_of(const std::vector<float>& tiles, int w, int h) {
  std::vector<bool> inside(std::size_t(w) * h, false);
  for (std::size_t r = 0; r + 12 <= tiles.size(); r += 12) {
    const float x0 = tiles[r], y0 = tiles[r + 1], x1 = tiles[r + 2], y1 = tiles[r + 5];
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const float cx = (x + 0.5f) / w * 2 - 1, cy = (y + 0.5f) / h * 2 - 1;
        if (cx > x0 && cx < x1 && cy > y0 && cy < y1) inside[std::size_t(y) * w + x] = true;
      }
  }
  return inside;
}

TEST(ScreenTiles, CoverTheTriangleAndLittleElse) {
  const int w = 160, h = 160;
  // Clip = position: the triangle spans pixels 40..80 on both axes.
  const TileCover cover = covered_tiles(one_triangle({-0.5f, -0.5f, 0}, {0, -0.5f, 0}, {-0.5f, 0, 0}), {kIdentity},
                                        kClipIsPosition, w, h);
  const std::vector<bool> inside = pixels_of(cover.triangles, w, h);
  for (int y = 40; y < 80; ++y)
    for (int x = 40; x < 80 - (y - 40); ++x) EXPECT_TRUE(inside[std::size_t(y) * w + x]) << x << "," << y;
  std::size_t count = 0;
  for (bool b : inside) count += b;
  // The bounding box, pixels 39..81 with its pixel of margin, rounded out to
  // 16-pixel tiles: tiles 2..5 on both axes, 16 of the 100.
  EXPECT_EQ(count, 16u * kTileSize * kTileSize);
  EXPECT_FALSE(inside[std::size_t(150) * w + 150]);
  EXPECT_EQ(cover.bounds.x0, 32);
  EXPECT_EQ(cover.bounds.y0, 32);
  EXPECT_EQ(cover.bounds.x1, 96);
  EXPECT_EQ(cover.bounds.y1, 96);
}

TEST(ScreenTiles, MovedByThePartsModelMatrix) {
  std::array<float, 16> shifted = kIdentity;
  shifted[12] = 1.0f;  // +1 in clip x: off the right edge
  const TileCover cover = covered_tiles(one_triangle({0.2f, 0, 0}, {0.5f, 0, 0}, {0.2f, 0.3f, 0}), {shifted},
                                        kClipIsPosition, 64, 64);
  EXPECT_TRUE(cover.triangles.empty());
  EXPECT_TRUE(cover.bounds.empty());
}

TEST(ScreenTiles, ATriangleThroughTheEyePlaneMarksEverything) {
  // The third corner has w = 0 under this projection (clip w = 1 + z).
  Mat4 vp = kClipIsPosition;
  vp[11] = 1;
  const TileCover cover = covered_tiles(one_triangle({0, 0, 0}, {0.1f, 0, 0}, {0, 0.1f, -1}), {kIdentity}, vp, 64, 48);
  const std::vector<bool> inside = pixels_of(cover.triangles, 64, 48);
  for (bool b : inside) ASSERT_TRUE(b);
  EXPECT_EQ(cover.bounds.x1, 64);
  EXPECT_EQ(cover.bounds.y1, 48);
}

// The shading pass writes the background over the bounds (rect_triangles) and
// lights the covered tiles: every covered pixel must lie inside the bounds, and the
// bounds' rectangle cover them exactly, at a size that is not a whole number of tiles.
TEST(ScreenTiles, TheBoundsHoldEveryCoveredTile) {
  const int w = 150, h = 90;
  ScreenGeometry g = one_triangle({-0.5f, -0.5f, 0}, {0, -0.5f, 0}, {-0.5f, 0, 0});
  g.positions.insert(g.positions.end(), {{0.6f, 0.5f, 0}, {0.99f, 0.5f, 0}, {0.99f, 0.95f, 0}});
  g.vertex_part.insert(g.vertex_part.end(), {0, 0, 0});
  g.indices.insert(g.indices.end(), {3, 4, 5});
  const TileCover cover = covered_tiles(g, {kIdentity}, kClipIsPosition, w, h);
  EXPECT_EQ(cover.bounds.x1, w);  // the second triangle's tiles reach past the right edge
  const std::vector<bool> covered = pixels_of(cover.triangles, w, h);
  const std::vector<bool> in_rect = pixels_of(rect_triangles(cover.bounds, w, h), w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::size_t i = std::size_t(y) * w + x;
      const PixelRect& r = cover.bounds;
      EXPECT_EQ(in_rect[i], x >= r.x0 && x < r.x1 && y >= r.y0 && y < r.y1) << x << "," << y;
      if (covered[i]) {
        EXPECT_TRUE(in_rect[i]) << x << "," << y;
      }
    }
  EXPECT_TRUE(rect_triangles(PixelRect{}, w, h).empty());
}

TEST(ScreenTiles, NothingToShadeWithoutTriangles) {
  EXPECT_TRUE(covered_tiles(ScreenGeometry{}, {}, kClipIsPosition, 64, 64).triangles.empty());
}

}  // namespace
}  // namespace shardkit::render
