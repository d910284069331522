#include "ship.h"

#include <cmath>

namespace shardkit::shot {
namespace {

struct ShipShape {
  // The right half (x > 0) from the tail to the nose, by increasing angle about the
  // origin; the tail's and the nose's points on the axis come before and after it.
  std::vector<Vec2> right_half;
  double tail = 0, nose = 0;  // z of the outline's points on the axis
  double thickness = 0;       // the slab, centred on y = 0
  double canopy_scale = 0;    // the canopy's outline: the ship's, scaled about the origin
  double canopy_height = 0;   // its dome's top above the slab
  std::array<double, 4> hull_colour{};
};

ShipShape shape_of(EnemyType type) {
  switch (type) {
    case EnemyType::Interceptor:
      return {{{0.35, -1.3}, {0.25, -0.9}, {1.1, -0.6}, {1.1, -0.25}, {0.3, 0.5}, {0.15, 1.2}},
              -1.0, 1.7, 0.3, 0.25, 0.18, {0.75, 0.12, 0.08, 1}};
    case EnemyType::Fighter:
      return {{{0.5, -1.6}, {0.35, -1.1}, {1.8, -0.9}, {1.8, -0.5}, {0.4, 0.6}, {0.2, 1.6}},
              -1.2, 2.3, 0.35, 0.22, 0.22, {0.32, 0.42, 0.26, 1}};
    case EnemyType::Boss:
      return {{{1.0, -2.6}, {0.8, -1.8}, {3.0, -1.6}, {3.2, -0.6}, {1.2, 0.3}, {2.0, 1.4}, {0.6, 1.8}, {0.4, 2.8}},
              -2.2, 3.4, 0.6, 0.2, 0.35, {0.42, 0.22, 0.52, 1}};
  }
  return {};
}

Vec3 at_height(Vec2 p, double y) { return {p.x, y, p.y}; }

// Triangles are added counter-clockwise seen from the side `outward` points to.
struct MeshBuilder {
  Mesh mesh;
  double uv_span = 1;

  std::uint32_t vertex(Vec3 p) {
    mesh.positions.push_back(p);
    return static_cast<std::uint32_t>(mesh.positions.size() - 1);
  }
  void triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c, Vec3 outward, std::uint32_t material,
                const std::array<Vec2, 3>& uv) {
    const Vec3& pa = mesh.positions[a];
    const bool flip = dot(cross(mesh.positions[b] - pa, mesh.positions[c] - pa), outward) < 0;
    mesh.triangles.push_back(flip ? std::array<std::uint32_t, 3>{a, c, b} : std::array<std::uint32_t, 3>{a, b, c});
    mesh.triangle_material.push_back(material);
    mesh.corner_uvs.insert(mesh.corner_uvs.end(), {uv[0], flip ? uv[2] : uv[1], flip ? uv[1] : uv[2]});
  }
  // Seen from above: the ship's top view over the unit square.
  Vec2 top_uv(std::uint32_t v) const {
    const Vec3& p = mesh.positions[v];
    return {0.5 + p.x / uv_span, 0.5 - p.z / uv_span};
  }
  void top_triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c, Vec3 outward, std::uint32_t material) {
    triangle(a, b, c, outward, material, {top_uv(a), top_uv(b), top_uv(c)});
  }
};

}  // namespace

std::vector<Vec2> ship_outline(EnemyType type) {
  const ShipShape s = shape_of(type);
  std::vector<Vec2> outline{{0, s.tail}};
  outline.insert(outline.end(), s.right_half.begin(), s.right_half.end());
  outline.push_back({0, s.nose});
  for (auto p = s.right_half.rbegin(); p != s.right_half.rend(); ++p) outline.push_back({-p->x, p->y});
  return outline;
}

double ship_thickness(EnemyType type) { return shape_of(type).thickness; }

Model ship_model(EnemyType type) {
  const ShipShape s = shape_of(type);
  const std::vector<Vec2> outline = ship_outline(type);
  const std::size_t n = outline.size();
  const double top = s.thickness / 2, bottom = -s.thickness / 2;
  MeshBuilder b;
  b.uv_span = 2 * std::max(s.nose - s.tail, 2 * s.right_half.front().x);
  std::vector<std::uint32_t> upper(n), lower(n), ring(n);
  for (std::size_t i = 0; i < n; ++i) {
    upper[i] = b.vertex(at_height(outline[i], top));
    lower[i] = b.vertex(at_height(outline[i], bottom));
    ring[i] = b.vertex(at_height(outline[i] * s.canopy_scale, top + 0.5 * s.canopy_height));
  }
  const std::uint32_t apex = b.vertex({0, top + s.canopy_height, 0});
  const std::uint32_t keel = b.vertex({0, bottom, 0});
  const Vec3 up{0, 1, 0}, down{0, -1, 0};
  double along = 0;  // the sides' u: distance round the outline
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    b.top_triangle(keel, lower[i], lower[j], down, 0);
    b.top_triangle(upper[i], upper[j], ring[j], up, 0);
    b.top_triangle(upper[i], ring[j], ring[i], up, 0);
    b.top_triangle(ring[i], ring[j], apex, up, 1);
    const Vec2 mid = (outline[i] + outline[j]) * 0.5;
    const Vec3 out{mid.x, 0, mid.y};
    const double next = along + std::hypot(outline[j].x - outline[i].x, outline[j].y - outline[i].y);
    const double u0 = along / b.uv_span, u1 = next / b.uv_span, v = s.thickness / b.uv_span;
    b.triangle(lower[i], lower[j], upper[j], out, 0, {Vec2{u0, v}, Vec2{u1, v}, Vec2{u1, 0}});
    b.triangle(lower[i], upper[j], upper[i], out, 0, {Vec2{u0, v}, Vec2{u1, 0}, Vec2{u0, 0}});
    along = next;
  }
  Model model;
  model.name = enemy_type_name(type);
  model.mesh = std::move(b.mesh);
  Material hull{.name = std::string(enemy_type_name(type)) + "_hull", .base_color = s.hull_colour};
  hull.metallic = 0.4;
  hull.roughness = 0.45;
  Material glass{.name = "canopy", .base_color = {0.08, 0.16, 0.4, 1}};
  glass.metallic = 0.1;
  glass.roughness = 0.1;
  model.materials = {hull, glass};
  return model;
}

}  // namespace shardkit::shot
