#include "domain_mesh.h"

#include <cmath>
#include <utility>
#include <numbers>

namespace shardkit::sim::detail {
namespace {

constexpr int kSegments = 48;  // around round shapes

// Triangles with their corner normals, wound counter-clockwise about their normals
// (turned round where the winding given disagrees).
struct MeshBuilder {
  Mesh mesh;
  void triangle(Vec3 a, Vec3 b, Vec3 c, Vec3 outward) {
    Vec3 n = normalized(cross(b - a, c - a));
    if (!(length(n) > 0)) return;
    if (dot(n, outward) < 0) std::swap(b, c), n = n * -1.0;
    put(a, b, c, n, n, n);
  }
  void smooth(Vec3 a, Vec3 b, Vec3 c, Vec3 na, Vec3 nb, Vec3 nc) {
    if (!(length(cross(b - a, c - a)) > 0)) return;
    if (dot(cross(b - a, c - a), na + nb + nc) < 0) std::swap(b, c), std::swap(nb, nc);
    put(a, b, c, na, nb, nc);
  }
  void quad(Vec3 a, Vec3 b, Vec3 c, Vec3 d, Vec3 outward) {
    triangle(a, b, c, outward);
    triangle(a, c, d, outward);
  }

 private:
  void put(Vec3 a, Vec3 b, Vec3 c, Vec3 na, Vec3 nb, Vec3 nc) {
    const auto first = static_cast<std::uint32_t>(mesh.positions.size());
    mesh.positions.insert(mesh.positions.end(), {a, b, c});
    mesh.triangles.push_back({first, first + 1, first + 2});
    mesh.triangle_material.push_back(0);
    mesh.corner_normals.insert(mesh.corner_normals.end(), {na, nb, nc});
  }
};

Vec3 around(Vec3 b1, Vec3 b2, int k) {
  const double t = 2 * std::numbers::pi * k / kSegments;
  return b1 * std::cos(t) + b2 * std::sin(t);
}

void box(MeshBuilder& m, Vec3 lo, Vec3 hi) {
  auto at = [&](int i) { return Vec3{i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z}; };
  const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  const Vec3 middle = (lo + hi) * 0.5;
  for (const auto& f : faces) {
    const Vec3 a = at(f[0]), b = at(f[1]), c = at(f[2]), d = at(f[3]);
    m.quad(a, b, c, d, (a + b + c + d) * 0.25 - middle);
  }
}

void sphere(MeshBuilder& m, Vec3 c, double r) {
  const int rings = kSegments / 2;
  auto point = [&](int ring, int k) {
    const double phi = std::numbers::pi * ring / rings, t = 2 * std::numbers::pi * k / kSegments;
    return Vec3{std::sin(phi) * std::cos(t), std::cos(phi), std::sin(phi) * std::sin(t)};
  };
  for (int ring = 0; ring < rings; ++ring)
    for (int k = 0; k < kSegments; ++k) {
      const Vec3 a = point(ring, k), b = point(ring, k + 1), d = point(ring + 1, k), e = point(ring + 1, k + 1);
      if (ring > 0) m.smooth(c + a * r, c + b * r, c + e * r, a, b, e);
      if (ring < rings - 1) m.smooth(c + a * r, c + e * r, c + d * r, a, e, d);
    }
}

// A cylinder or cone along p0 -> p0 + u, radius r0 at p0 and r1 at the far end, with
// smooth sides and flat ends.
void round_solid(MeshBuilder& m, Vec3 p0, Vec3 u, Vec3 b1, Vec3 b2, double r0, double r1) {
  const Vec3 axis = normalized(u), p1 = p0 + u;
  const double slope = (r0 - r1) / length(u);
  for (int k = 0; k < kSegments; ++k) {
    const Vec3 a = around(b1, b2, k), b = around(b1, b2, k + 1);
    const Vec3 na = normalized(a + axis * slope), nb = normalized(b + axis * slope);
    if (r0 > 0) m.smooth(p0 + a * r0, p1 + b * r1, p0 + b * r0, na, nb, nb), m.triangle(p0, p0 + b * r0, p0 + a * r0, axis * -1.0);
    if (r1 > 0) m.smooth(p0 + a * r0, p1 + a * r1, p1 + b * r1, na, na, nb), m.triangle(p1, p1 + a * r1, p1 + b * r1, axis);
  }
}

void disc(MeshBuilder& m, Vec3 c, Vec3 n, Vec3 u, Vec3 v, double r_in, double r_out) {
  for (int k = 0; k < kSegments; ++k) {
    const Vec3 a = around(u, v, k), b = around(u, v, k + 1);
    if (r_in > 0) m.quad(c + a * r_in, c + a * r_out, c + b * r_out, c + b * r_in, n);
    else m.triangle(c, c + a * r_out, c + b * r_out, n);
  }
}

}  // namespace

Scenery domain_scenery(const Domain& d, const std::string& name, Vec3 centre, double extent) {
  using K = DomainKind;
  MeshBuilder m;
  bool flat = true;
  switch (d.kind) {
    case K::Plane: {
      Vec3 a, b;
      orthonormal_basis(d.n, a, b);
      const Vec3 c = centre - d.n * (dot(d.n, centre) - d.d);
      const double h = 0.5 * extent;
      m.quad(c - a * h - b * h, c + a * h - b * h, c + a * h + b * h, c - a * h + b * h, d.n);
      break;
    }
    case K::Triangle: m.triangle(d.p0, d.p1, d.p2, d.n); break;
    case K::Rectangle: m.quad(d.p0, d.p0 + d.u, d.p0 + d.u + d.v, d.p0 + d.v, d.n); break;
    case K::Disc: disc(m, d.p0, d.n, d.u, d.v, d.r_in, d.r_out); break;
    case K::Box: box(m, d.p0, d.p1), flat = false; break;
    case K::Sphere: sphere(m, d.p0, d.r_out), flat = false; break;
    case K::Cylinder: round_solid(m, d.p0, d.u, d.b1, d.b2, d.r_out, d.r_out), flat = false; break;
    case K::Cone: round_solid(m, d.p0, d.u, d.b1, d.b2, 0, d.r_out), flat = false; break;
    default: break;
  }
  Scenery s;
  s.name = name;
  s.mesh = std::move(m.mesh);
  Material grey;
  grey.name = "collider";
  grey.base_color = {0.5, 0.5, 0.5, 1};
  grey.roughness = 0.85;
  grey.double_sided = flat;
  s.materials.push_back(grey);
  return s;
}

}  // namespace shardkit::sim::detail
