#include "crack_neighbours.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace shardkit::sim::detail {
namespace {

struct CapTriangle {
  std::array<Vec3, 3> corner;  // world space
  Vec3 normal;                 // unit
  double offset = 0;           // normal . x on its plane
  double area = 0;
  Vec3 centroid;
};

struct Caps {
  std::vector<CapTriangle> triangles;
  Vec3 lo{HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi{-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
};

Caps caps_of(const Part& part, int interior) {
  Caps caps;
  const Mesh& m = part.mesh;
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    if (t >= m.triangle_material.size() || static_cast<int>(m.triangle_material[t]) != interior) continue;
    CapTriangle c;
    for (int k = 0; k < 3; ++k) c.corner[k] = part.centre_of_mass + m.positions[m.triangles[t][k]];
    const Vec3 n = cross(c.corner[1] - c.corner[0], c.corner[2] - c.corner[0]);
    c.area = 0.5 * length(n);
    if (!(c.area > 0)) continue;
    c.normal = n * (0.5 / c.area);
    c.offset = dot(c.normal, c.corner[0]);
    c.centroid = (c.corner[0] + c.corner[1] + c.corner[2]) * (1.0 / 3);
    for (const Vec3& p : c.corner) caps.lo = min_each(caps.lo, p), caps.hi = max_each(caps.hi, p);
    caps.triangles.push_back(c);
  }
  return caps;
}

bool boxes_touch(const Caps& a, const Caps& b, double tolerance) {
  return a.lo.x <= b.hi.x + tolerance && b.lo.x <= a.hi.x + tolerance && a.lo.y <= b.hi.y + tolerance &&
         b.lo.y <= a.hi.y + tolerance && a.lo.z <= b.hi.z + tolerance && b.lo.z <= a.hi.z + tolerance;
}

// Is p (on t's plane) inside triangle t, edges included within the tolerance?
bool inside(const CapTriangle& t, Vec3 p, double tolerance) {
  for (int k = 0; k < 3; ++k) {
    const Vec3 edge = t.corner[(k + 1) % 3] - t.corner[k];
    const Vec3 inward = cross(t.normal, edge);
    if (dot(p - t.corner[k], inward) < -tolerance * length(inward)) return false;
  }
  return true;
}

// The area of a's caps lying on b's, facing the other way.
double shared_area(const Caps& a, const Caps& b, double tolerance) {
  double area = 0;
  for (const CapTriangle& s : a.triangles)
    for (const CapTriangle& t : b.triangles)
      if (dot(s.normal, t.normal) < -1 + 1e-6 && std::abs(dot(t.normal, s.centroid) - t.offset) <= tolerance &&
          inside(t, s.centroid, tolerance)) {
        area += s.area;
        break;
      }
  return area;
}

}  // namespace

std::vector<std::vector<Part::Neighbour>> crack_neighbours(const PartsScene& scene) {
  std::vector<Caps> caps;
  Vec3 lo{HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi{-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
  for (const Part& p : scene.parts) {
    caps.push_back(caps_of(p, scene.interior_material));
    const Caps& c = caps.back();
    if (c.triangles.empty()) continue;
    lo = min_each(lo, c.lo), hi = max_each(hi, c.hi);
  }
  std::vector<std::vector<Part::Neighbour>> out(scene.parts.size());
  if (!(lo.x <= hi.x)) return out;
  const double tolerance = 1e-6 * std::max(length(hi - lo), 1e-300);
  for (std::size_t i = 0; i < caps.size(); ++i)
    for (std::size_t j = i + 1; j < caps.size(); ++j) {
      if (caps[i].triangles.empty() || caps[j].triangles.empty() || !boxes_touch(caps[i], caps[j], tolerance)) continue;
      const double area = std::min(shared_area(caps[i], caps[j], tolerance), shared_area(caps[j], caps[i], tolerance));
      if (area > 0) {
        out[i].push_back({static_cast<int>(j), area});
        out[j].push_back({static_cast<int>(i), area});
      }
    }
  for (auto& list : out)
    std::sort(list.begin(), list.end(), [](const Part::Neighbour& a, const Part::Neighbour& b) { return a.part < b.part; });
  return out;
}

}  // namespace shardkit::sim::detail
