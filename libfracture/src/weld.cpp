#include "weld.h"

#include <algorithm>
#include <bit>
#include <numeric>

#include "shardkit/mix64.h"

#include "shardkit/parallel.h"

namespace shardkit::fracture::detail {
namespace {

double canonical_zero(double x) { return x == 0 ? 0.0 : x; }

// For each input vertex, the lowest index of a vertex at the same position: open-
// addressing tables keyed by the coordinates' bits (-0 folded onto +0), filled in
// index order. The hash's top bit picks one of two tables, and each table is
// one job that reads every position and keeps those that hash to it, so equal
// positions meet in one table in index order, as in one pass, for any thread count.
// The tables are only looked up, never iterated, so their order cannot reach the
// output; a sort of the positions did the same in four times the time.
std::vector<std::uint32_t> representatives(const std::vector<Vec3>& positions, const Parallel& parallel) {
  constexpr std::uint32_t kEmpty = 0xffffffffu;
  const std::size_t n = positions.size();
  const std::size_t partitions = n < kFacesPerBlock ? 1 : 2;
  std::size_t size = 16;
  while (size < 2 * n / partitions) size *= 2;
  auto bits = [](double v) { return std::bit_cast<std::uint64_t>(canonical_zero(v)); };
  std::vector<std::uint32_t> rep(n);
  parallel.for_each(partitions, [&](std::size_t part) {
    std::vector<std::uint32_t> table(size, kEmpty);
    for (std::uint32_t i = 0; i < n; ++i) {
      const Vec3& p = positions[i];
      const std::uint64_t x = bits(p.x), y = bits(p.y), z = bits(p.z);
      const std::uint64_t hash = mix64(x ^ mix64(y ^ mix64(z)));
      if (partitions > 1 && (hash >> 63) != part) continue;
      std::size_t slot = hash & (size - 1);
      while (true) {
        const std::uint32_t at = table[slot];
        if (at == kEmpty) {
          table[slot] = i;
          rep[i] = i;
          break;
        }
        const Vec3& q = positions[at];
        if (bits(q.x) == x && bits(q.y) == y && bits(q.z) == z) {
          rep[i] = at;
          break;
        }
        slot = (slot + 1) & (size - 1);
      }
    }
  });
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
