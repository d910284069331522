// Procedural meshes the benchmarks share, so every figure names the same geometry.
#pragma once

#include <cmath>
#include <numbers>

#include "shardkit/model.h"

namespace shardkit::bench_shapes {

// A torus of major radius 1 and minor radius 0.35 in the xy plane, nu x nv quads
// split into 2 * nu * nv triangles, with one material.
inline Model torus(int nu, int nv, Material material = Material{.name = "surface"}) {
  Model m;
  m.name = "torus";
  m.materials.push_back(std::move(material));
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      double u = 2 * std::numbers::pi * i / nu, v = 2 * std::numbers::pi * j / nv;
      double r = 1.0 + 0.35 * std::cos(v);
      m.mesh.positions.push_back({r * std::cos(u), r * std::sin(u), 0.35 * std::sin(v)});
    }
  auto at = [&](int i, int j) { return static_cast<std::uint32_t>((i % nu) * nv + (j % nv)); };
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      m.mesh.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      m.mesh.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  m.mesh.triangle_material.assign(m.mesh.triangles.size(), 0);
  return m;
}

}  // namespace shardkit::bench_shapes
