#include "shadow_casters.h"

#include <meshoptimizer.h>

namespace shardkit::render {

std::vector<std::uint32_t> simplified_casters(std::span<const float> positions,
                                              std::span<const std::uint32_t> triangles, float tolerance) {
  std::vector<std::uint32_t> kept(triangles.begin(), triangles.end());
  const std::size_t vertices = positions.size() / 3;
  if (tolerance <= 0 || kept.size() < 3 || vertices == 0) return kept;
  constexpr std::size_t kStride = 3 * sizeof(float);
  // One vertex per position, and only the ones the triangles use, so that the
  // simplifier sees the surface's topology: render vertices split for normals or uvs,
  // or left over from triangles not passed, would count as seams it must keep.
  std::vector<std::uint32_t> to_unique(vertices);
  const std::size_t unique = meshopt_generateVertexRemap(to_unique.data(), kept.data(), kept.size(), positions.data(),
                                                         vertices, kStride);
  std::vector<float> unique_positions(unique * 3);
  meshopt_remapVertexBuffer(unique_positions.data(), positions.data(), vertices, kStride, to_unique.data());
  std::vector<std::uint32_t> welded(kept.size()), original(unique);
  meshopt_remapIndexBuffer(welded.data(), kept.data(), kept.size(), to_unique.data());
  for (std::size_t v = vertices; v-- > 0;)  // the first vertex at each position stands for it
    if (to_unique[v] != ~0u) original[to_unique[v]] = std::uint32_t(v);
  // The simplifier takes its error relative to the mesh's extent.
  const float extent = meshopt_simplifyScale(unique_positions.data(), unique, kStride);
  if (!(extent > 0)) return kept;
  std::vector<std::uint32_t> simplified(welded.size());
  const std::size_t count = meshopt_simplify(simplified.data(), welded.data(), welded.size(), unique_positions.data(),
                                             unique, kStride, 0, tolerance / extent, 0, nullptr);
  simplified.resize(count);
  for (std::uint32_t& i : simplified) i = original[i];
  return simplified;
}

}  // namespace shardkit::render
