#include "normals.h"

#include <cmath>
#include <numbers>

namespace shardkit::fracture::detail {
void generate_corner_normals(WorkMesh& mesh, std::uint32_t first_cap_material, double crease_degrees,
                             const Parallel& parallel) {
  const std::size_t n = mesh.triangles.size();
  auto is_cap = [&](std::size_t f) { return mesh.materials[f] >= first_cap_material; };
  // The cross product's length is twice the area: this is the area weighting.
  std::vector<Vec3> face_area(n), face_normal(n);
  parallel.for_blocks(n, kFacesPerBlock, [&](std::size_t begin, std::size_t end) {
    for (std::size_t f = begin; f < end; ++f) {
      if (is_cap(f)) continue;
      const Triangle& t = mesh.triangles[f];
      face_area[f] = cross(mesh.positions[t[1]] - mesh.positions[t[0]], mesh.positions[t[2]] - mesh.positions[t[0]]);
      face_normal[f] = normalized(face_area[f]);
    }
  });
  // One pass in face order: each vertex's sum has the same bits for any thread count.
  std::vector<Vec3> vertex_normal(mesh.positions.size());
  for (std::size_t f = 0; f < n; ++f) {
    if (is_cap(f)) continue;
    for (std::uint32_t v : mesh.triangles[f]) vertex_normal[v] = vertex_normal[v] + face_area[f];
  }
  parallel.for_blocks(vertex_normal.size(), kFacesPerBlock, [&](std::size_t v0, std::size_t v1) {
    for (std::size_t v = v0; v < v1; ++v) vertex_normal[v] = normalized(vertex_normal[v]);
  });
  const double min_cos = std::cos(crease_degrees * std::numbers::pi / 180.0);
  mesh.corner_normals.assign(3 * n, Vec3{});
  parallel.for_blocks(n, kFacesPerBlock, [&](std::size_t begin, std::size_t end) {
    for (std::size_t f = begin; f < end; ++f) {
      if (is_cap(f)) continue;
      for (int c = 0; c < 3; ++c) {
        const Vec3& smooth = vertex_normal[mesh.triangles[f][c]];
        mesh.corner_normals[3 * f + c] = dot(smooth, face_normal[f]) >= min_cos ? smooth : face_normal[f];
      }
    }
  });
  mesh.has_normals = true;
}

}  // namespace shardkit::fracture::detail
