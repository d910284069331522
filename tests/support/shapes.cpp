#include "shapes.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <set>
#include <tuple>

namespace shardkit::test {
namespace {

void add_quad(Mesh& m, std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
  m.triangles.push_back({a, b, c});
  m.triangles.push_back({a, c, d});
}

void finish(Mesh& m) { m.triangle_material.assign(m.triangles.size(), 0); }

}  // namespace

Mesh cube_mesh(Vec3 lo, Vec3 hi) {
  Mesh m;
  for (int i = 0; i < 8; ++i)
    m.positions.push_back({i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z});
  add_quad(m, 0, 2, 3, 1);  // z = lo
  add_quad(m, 4, 5, 7, 6);  // z = hi
  add_quad(m, 0, 1, 5, 4);  // y = lo
  add_quad(m, 2, 6, 7, 3);  // y = hi
  add_quad(m, 0, 4, 6, 2);  // x = lo
  add_quad(m, 1, 3, 7, 5);  // x = hi
  finish(m);
  return m;
}

Mesh uv_sphere_mesh(Vec3 centre, double radius, int stacks, int slices) {
  Mesh m;
  m.positions.push_back(centre + Vec3{0, 0, -radius});
  for (int i = 1; i < stacks; ++i) {
    double phi = std::numbers::pi * i / stacks - std::numbers::pi / 2;
    for (int j = 0; j < slices; ++j) {
      double theta = 2 * std::numbers::pi * j / slices;
      m.positions.push_back(centre + Vec3{radius * std::cos(phi) * std::cos(theta),
                                          radius * std::cos(phi) * std::sin(theta), radius * std::sin(phi)});
    }
  }
  m.positions.push_back(centre + Vec3{0, 0, radius});
  auto ring = [&](int i, int j) { return static_cast<std::uint32_t>(1 + (i - 1) * slices + (j % slices)); };
  const std::uint32_t top = static_cast<std::uint32_t>(m.positions.size() - 1);
  for (int j = 0; j < slices; ++j) m.triangles.push_back({0, ring(1, j + 1), ring(1, j)});
  for (int i = 1; i + 1 < stacks; ++i)
    for (int j = 0; j < slices; ++j) add_quad(m, ring(i, j), ring(i, j + 1), ring(i + 1, j + 1), ring(i + 1, j));
  for (int j = 0; j < slices; ++j) m.triangles.push_back({ring(stacks - 1, j), ring(stacks - 1, j + 1), top});
  finish(m);
  return m;
}

Mesh torus_mesh(double major_radius, double minor_radius, int major_segments, int minor_segments) {
  Mesh m;
  for (int i = 0; i < major_segments; ++i) {
    double u = 2 * std::numbers::pi * i / major_segments;
    for (int j = 0; j < minor_segments; ++j) {
      double v = 2 * std::numbers::pi * j / minor_segments;
      double r = major_radius + minor_radius * std::cos(v);
      m.positions.push_back({r * std::cos(u), r * std::sin(u), minor_radius * std::sin(v)});
    }
  }
  auto at = [&](int i, int j) {
    return static_cast<std::uint32_t>((i % major_segments) * minor_segments + (j % minor_segments));
  };
  for (int i = 0; i < major_segments; ++i)
    for (int j = 0; j < minor_segments; ++j) add_quad(m, at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
  finish(m);
  return m;
}

Mesh hollow_sphere_mesh(double outer_radius, double inner_radius, int stacks, int slices) {
  Mesh outer = uv_sphere_mesh({}, outer_radius, stacks, slices);
  Mesh inner = uv_sphere_mesh({}, inner_radius, stacks, slices);
  for (auto& t : inner.triangles) std::swap(t[1], t[2]);
  return merged(outer, inner);
}

Mesh voxel_mesh(const std::vector<std::array<int, 3>>& cells, double cell) {
  std::set<std::array<int, 3>> filled(cells.begin(), cells.end());
  Mesh m;
  std::map<std::array<int, 3>, std::uint32_t> index;
  auto vertex = [&](std::array<int, 3> p) {
    auto [it, inserted] = index.try_emplace(p, static_cast<std::uint32_t>(m.positions.size()));
    if (inserted) m.positions.push_back({p[0] * cell, p[1] * cell, p[2] * cell});
    return it->second;
  };
  for (const auto& c : filled) {
    for (int axis = 0; axis < 3; ++axis) {
      for (int dir : {-1, 1}) {
        std::array<int, 3> n = c;
        n[axis] += dir;
        if (filled.count(n)) continue;
        // The face's four corners, counter-clockwise seen from outside.
        int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
        std::array<int, 3> base = c;
        if (dir > 0) base[axis] += 1;
        std::array<std::array<int, 3>, 4> q{base, base, base, base};
        q[1][a1] += 1;
        q[2][a1] += 1;
        q[2][a2] += 1;
        q[3][a2] += 1;
        std::uint32_t v[4];
        for (int k = 0; k < 4; ++k) v[k] = vertex(q[k]);
        if (dir > 0) add_quad(m, v[0], v[1], v[2], v[3]);
        else add_quad(m, v[0], v[3], v[2], v[1]);
      }
    }
  }
  finish(m);
  return m;
}

Mesh u_shape_mesh() {
  std::vector<std::array<int, 3>> cells;
  for (int x = 0; x < 3; ++x) cells.push_back({x, 0, 0});
  for (int z = 1; z < 3; ++z) {
    cells.push_back({0, 0, z});
    cells.push_back({2, 0, z});
  }
  return voxel_mesh(cells, 1.0);
}

Mesh transformed(Mesh mesh, double scale, Vec3 offset) {
  for (Vec3& p : mesh.positions) p = p * scale + offset;
  return mesh;
}

Mesh merged(const Mesh& a, const Mesh& b) {
  Mesh m = a;
  std::uint32_t base = static_cast<std::uint32_t>(a.positions.size());
  m.positions.insert(m.positions.end(), b.positions.begin(), b.positions.end());
  for (auto t : b.triangles) m.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  m.triangle_material.insert(m.triangle_material.end(), b.triangle_material.begin(), b.triangle_material.end());
  return m;
}

Model as_model(Mesh mesh, const std::string& name) {
  Model model;
  model.name = name;
  model.mesh = std::move(mesh);
  model.materials.push_back(Material{.name = "surface"});
  return model;
}

}  // namespace shardkit::test
