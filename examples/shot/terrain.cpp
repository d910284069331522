#include "terrain.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "shardkit/image.h"
#include "shardkit/io/png_preview.h"
#include "shardkit/mix64.h"

namespace shardkit::shot {
namespace {

// Draw k of fault f, in [0, 1): counter-based, so no draw depends on another's order.
double draw(std::uint64_t seed, int fault, int k) {
  return unit_interval_of(mix64(mix64(seed ^ 0x7465727261696eULL) + std::uint64_t(fault) * 0x100000001b3ULL +
                                std::uint64_t(k)));
}

Status check(const TerrainSettings& s) {
  if (s.points < 3 || s.points > 4097) return input_error("terrain: points must be 3 to 4097 a side");
  if (!(s.spacing > 0) || !std::isfinite(s.spacing)) return input_error("terrain: spacing must be finite and > 0");
  if (s.faults < 0 || s.faults > 1000000) return input_error("terrain: faults must be 0 to 1000000");
  if (!(s.fault_step >= 0) || !std::isfinite(s.fault_step)) return input_error("terrain: the fault step must be finite and >= 0");
  if (!(s.min_height <= 0 && 0 <= s.max_height && s.min_height < s.max_height) || !std::isfinite(s.min_height) ||
      !std::isfinite(s.max_height))
    return input_error("terrain: the height limits must be finite with min <= 0 <= max and min < max");
  if (s.fault_step > s.max_height - s.min_height)
    return input_error("terrain: the fault step must not exceed the height range");
  return {};
}

// Back inside the limits by a half to all of |step| (random), never onto them.
double pushed_back(double h, const TerrainSettings& s, double step, double u) {
  const double back = std::abs(step) * (0.5 + 0.5 * u);
  if (h > s.max_height) return s.max_height - back;
  if (h < s.min_height) return s.min_height + back;
  return h;
}

}  // namespace

Vec3 HeightField::position(int i, int j) const {
  const double half = (points - 1) / 2.0;
  return {(i - half) * spacing, height[std::size_t(j) * std::size_t(points) + std::size_t(i)], (j - half) * spacing};
}

Result<HeightField> fault_line_terrain(const TerrainSettings& s) {
  if (Status c = check(s); !c) return c.error();
  HeightField field{s.points, s.spacing, s.min_height, s.max_height,
                    std::vector<double>(std::size_t(s.points) * std::size_t(s.points), 0.0)};
  const double half = (s.points - 1) / 2.0;
  for (int f = 0; f < s.faults; ++f) {
    const double angle = 2 * std::numbers::pi * draw(s.seed, f, 0);
    const double nx = std::cos(angle), nz = std::sin(angle);
    const double step = (2 * draw(s.seed, f, 1) - 1) * s.fault_step;
    const double u = draw(s.seed, f, 2);
    for (int j = 1; j < s.points - 1; ++j)
      for (int i = 1; i < s.points - 1; ++i) {
        if (nx * (i - half) + nz * (j - half) <= 0) continue;  // the other side, or on the line
        double& h = field.height[std::size_t(j) * std::size_t(s.points) + std::size_t(i)];
        h = pushed_back(h + step, s, step, u);
      }
  }
  return field;
}

namespace {

// The board's texture: per square one tile (a lighter face inside a darker rim, the
// squares' grid), scaled by the ground's height there, 0.35 at the board's lowest
// point to 1 at its highest, as the seed shades it.
Image board_texture(const HeightField& field, int texels) {
  const int squares = field.points - 1, side = squares * texels;
  FrameImage im;
  im.width = im.height = side;
  im.rgba.resize(std::size_t(side) * std::size_t(side) * 4);
  // Lightness spans the board's own heights (a board well inside its limits would
  // otherwise look flat).
  const auto [lowest, highest] = std::minmax_element(field.height.begin(), field.height.end());
  const double bottom = *lowest, range = std::max(*highest - *lowest, 1e-9);
  for (int y = 0; y < side; ++y)
    for (int x = 0; x < side; ++x) {
      // Bilinear height at the texel's centre (v runs along +z, row 0 at v = 0).
      const double gx = (x + 0.5) / texels, gz = (y + 0.5) / texels;
      const int i = std::min(int(gx), squares - 1), j = std::min(int(gz), squares - 1);
      const double fx = gx - i, fz = gz - j;
      auto h = [&](int a, int b) { return field.height[std::size_t(b) * std::size_t(field.points) + std::size_t(a)]; };
      const double height = (h(i, j) * (1 - fx) + h(i + 1, j) * fx) * (1 - fz) + (h(i, j + 1) * (1 - fx) + h(i + 1, j + 1) * fx) * fz;
      const double light = 0.35 + 0.65 * std::clamp((height - bottom) / range, 0.0, 1.0);
      const int tx = x % texels, ty = y % texels;
      const bool rim = tx == 0 || ty == 0 || tx == texels - 1 || ty == texels - 1;
      const double tile = rim ? 0.7 : 1.0;
      const double base[3] = {0.30, 0.42, 0.20};  // moss green, linear
      float* px = &im.rgba[(std::size_t(y) * std::size_t(side) + std::size_t(x)) * 4];
      for (int c = 0; c < 3; ++c) px[c] = float(base[c] * tile * light);
      px[3] = 1;
    }
  Image image;
  image.name = "terrain";
  image.mime_type = "image/png";
  Result<std::vector<std::uint8_t>> png = io::encode_png_preview(im);
  if (png) image.bytes = std::move(*png);
  return image;
}

Vec3 smooth_normal(const HeightField& f, int i, int j) {
  auto at = [&](int a, int b) {
    a = std::clamp(a, 0, f.points - 1), b = std::clamp(b, 0, f.points - 1);
    return f.height[std::size_t(b) * std::size_t(f.points) + std::size_t(a)];
  };
  const double dx = (at(i + 1, j) - at(i - 1, j)) / (2 * f.spacing), dz = (at(i, j + 1) - at(i, j - 1)) / (2 * f.spacing);
  return normalized(Vec3{-dx, 1, -dz});
}

}  // namespace

Result<Scenery> terrain_scenery(const HeightField& field, int texels, Vec3 origin) {
  if (field.points < 2 || field.height.size() != std::size_t(field.points) * std::size_t(field.points))
    return internal_error("terrain_scenery: the height field does not match its size");
  if (texels < 1 || texels > 64) return input_error("terrain: texels a square must be 1 to 64");
  Scenery s;
  s.name = "terrain";
  const int n = field.points, squares = n - 1;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) s.mesh.positions.push_back(field.position(i, j) + origin);
  auto index = [n](int i, int j) { return std::uint32_t(j * n + i); };
  auto corner = [&](int i, int j) {
    s.mesh.corner_normals.push_back(smooth_normal(field, i, j));
    s.mesh.corner_uvs.push_back({double(i) / squares, double(j) / squares});
  };
  for (int j = 0; j < squares; ++j)
    for (int i = 0; i < squares; ++i) {
      // Counter-clockwise seen from +y: (i, j), (i, j + 1), (i + 1, j + 1), then
      // (i, j), (i + 1, j + 1), (i + 1, j).
      const int tri[2][3][2] = {{{i, j}, {i, j + 1}, {i + 1, j + 1}}, {{i, j}, {i + 1, j + 1}, {i + 1, j}}};
      for (const auto& t : tri) {
        s.mesh.triangles.push_back({index(t[0][0], t[0][1]), index(t[1][0], t[1][1]), index(t[2][0], t[2][1])});
        s.mesh.triangle_material.push_back(0);
        for (const auto& c : t) corner(c[0], c[1]);
      }
    }
  Material ground;
  ground.name = "terrain";
  ground.roughness = 0.95;
  ground.base_color_image = 0;
  s.materials.push_back(ground);
  s.images.push_back(board_texture(field, texels));
  if (s.images[0].bytes.empty()) return internal_error("terrain: encoding the texture failed");
  return s;
}

}  // namespace shardkit::shot
