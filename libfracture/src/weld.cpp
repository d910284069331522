#include "weld.h"

#include <algorithm>
#include <numeric>

#include "shardkit/parallel.h"

namespace shardkit::fracture::detail {
namespace {

double canonical_zero(double x) { return x == 0 ? 0.0 : x; }

struct Keyed {
  double x, y, z;
  std::uint32_t index;
};

// For each input vertex, the lowest index of a vertex at the same position. Working
// in input indices keeps the later passes in the input's (cache-friendly) order.
std::vector<std::uint32_t> representatives(const std::vector<Vec3>& positions, const Parallel& parallel) {
  std::vector<Keyed> keyed(positions.size());
  for (std::uint32_t i = 0; i < positions.size(); ++i) {
    const Vec3& p = positions[i];
    keyed[i] = {canonical_zero(p.x), canonical_zero(p.y), canonical_zero(p.z), i};
  }
  // The index breaks ties, so the order is total (the result cannot depend on how
  // the sort is split) and the first of a run is its lowest.
  auto less = [](const Keyed& a, const Keyed& b) {
    if (a.x != b.x) return a.x < b.x;
    if (a.y != b.y) return a.y < b.y;
    if (a.z != b.z) return a.z < b.z;
    return a.index < b.index;
  };
  const auto middle = keyed.begin() + keyed.size() / 2;
  auto sort_half = [&](std::size_t half) {
    if (half == 0) std::sort(keyed.begin(), middle, less);
    else std::sort(middle, keyed.end(), less);
  };
  if (keyed.size() < 50000) sort_half(0), sort_half(1);
  else parallel.for_each(2, sort_half);
  std::inplace_merge(keyed.begin(), middle, keyed.end(), less);
  std::vector<std::uint32_t> rep(positions.size());
  std::uint32_t current = 0;
  for (std::size_t i = 0; i < keyed.size(); ++i) {
    const Keyed& k = keyed[i];
    if (i == 0 || k.x != keyed[i - 1].x || k.y != keyed[i - 1].y || k.z != keyed[i - 1].z) current = k.index;
    rep[k.index] = current;
  }
  return rep;
}

Vec3 canonical(const Vec3& p) { return {canonical_zero(p.x), canonical_zero(p.y), canonical_zero(p.z)}; }

}  // namespace

WorkMesh weld_exact(const Mesh& mesh, WeldStats& stats, const Parallel& parallel) {
  const std::vector<std::uint32_t> rep = representatives(mesh.positions, parallel);
  WorkMesh out;
  out.has_normals = mesh.has_normals();
  out.has_uvs = mesh.has_uvs();
  // Renumber in order of first use so the output does not depend on sort order.
  std::vector<std::uint32_t> renumber(mesh.positions.size(), kNoPlane);
  std::vector<std::uint8_t> used(mesh.positions.size(), 0);  // by any triangle, kept or not
  out.positions.reserve(mesh.positions.size());
  out.triangles.reserve(mesh.triangles.size());
  out.materials.reserve(mesh.triangles.size());
  if (out.has_normals) out.corner_normals.reserve(mesh.corner_normals.size());
  if (out.has_uvs) out.corner_uvs.reserve(mesh.corner_uvs.size());
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    Triangle tri;
    for (int c = 0; c < 3; ++c) {
      used[mesh.triangles[t][c]] = 1;
      tri[c] = rep[mesh.triangles[t][c]];
    }
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[2] == tri[0]) {
      ++stats.degenerate_triangles;
      continue;
    }
    for (int c = 0; c < 3; ++c) {
      std::uint32_t& r = renumber[tri[c]];
      if (r == kNoPlane) {
        r = static_cast<std::uint32_t>(out.positions.size());
        out.positions.push_back(canonical(mesh.positions[tri[c]]));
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
  const std::size_t used_inputs = static_cast<std::size_t>(std::count(used.begin(), used.end(), 1));
  stats.unreferenced_vertices = mesh.positions.size() - used_inputs;
  stats.merged_vertices = used_inputs - out.positions.size();
  out.on_planes.assign(out.positions.size(), OnPlanes{});
  return out;
}

}  // namespace shardkit::fracture::detail
