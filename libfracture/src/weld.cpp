#include "weld.h"

#include <algorithm>
#include <numeric>
#include <tuple>

namespace shardkit::fracture::detail {
namespace {

double canonical_zero(double x) { return x == 0 ? 0.0 : x; }

// For each input vertex, the index of its distinct position (in sorted order).
std::vector<std::uint32_t> unique_position_ids(const std::vector<Vec3>& positions, std::vector<Vec3>& unique) {
  std::vector<std::uint32_t> order(positions.size());
  std::iota(order.begin(), order.end(), 0u);
  auto key = [&](std::uint32_t i) {
    const Vec3& p = positions[i];
    return std::make_tuple(canonical_zero(p.x), canonical_zero(p.y), canonical_zero(p.z));
  };
  std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return key(a) < key(b); });
  std::vector<std::uint32_t> id(positions.size());
  for (std::size_t i = 0; i < order.size(); ++i) {
    if (i == 0 || key(order[i]) != key(order[i - 1])) {
      const Vec3& p = positions[order[i]];
      unique.push_back({canonical_zero(p.x), canonical_zero(p.y), canonical_zero(p.z)});
    }
    id[order[i]] = static_cast<std::uint32_t>(unique.size() - 1);
  }
  return id;
}

}  // namespace

WorkMesh weld_exact(const Mesh& mesh, WeldStats& stats) {
  std::vector<Vec3> unique;
  std::vector<std::uint32_t> id = unique_position_ids(mesh.positions, unique);

  WorkMesh out;
  out.has_normals = mesh.has_normals();
  out.has_uvs = mesh.has_uvs();
  // Renumber in order of first use so the output does not depend on sort order.
  std::vector<std::uint32_t> renumber(unique.size(), kNoPlane);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    Triangle tri;
    for (int c = 0; c < 3; ++c) tri[c] = id[mesh.triangles[t][c]];
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[2] == tri[0]) {
      ++stats.degenerate_triangles;
      continue;
    }
    for (int c = 0; c < 3; ++c) {
      std::uint32_t& r = renumber[tri[c]];
      if (r == kNoPlane) {
        r = static_cast<std::uint32_t>(out.positions.size());
        out.positions.push_back(unique[tri[c]]);
      }
      tri[c] = r;
    }
    out.triangles.push_back(tri);
    out.materials.push_back(t < mesh.triangle_material.size() ? mesh.triangle_material[t] : 0);
    for (int c = 0; c < 3; ++c) {
      if (out.has_normals) out.corner_normals.push_back(mesh.corner_normals[3 * t + c]);
      if (out.has_uvs) out.corner_uvs.push_back(mesh.corner_uvs[3 * t + c]);
    }
  }
  // Vertices of the input that no kept triangle uses.
  std::vector<bool> used(mesh.positions.size(), false);
  for (const auto& tri : mesh.triangles)
    for (auto v : tri) used[v] = true;
  std::size_t used_inputs = static_cast<std::size_t>(std::count(used.begin(), used.end(), true));
  stats.unreferenced_vertices = mesh.positions.size() - used_inputs;
  stats.merged_vertices = used_inputs - out.positions.size();
  out.on_planes.assign(out.positions.size(), OnPlanes{});
  return out;
}

}  // namespace shardkit::fracture::detail
