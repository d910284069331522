#include "normals.h"

#include <cmath>
#include <numbers>

namespace shardkit::fracture::detail {

void generate_corner_normals(WorkMesh& mesh, std::uint32_t first_cap_material, double crease_degrees) {
  const std::size_t n = mesh.triangles.size();
  std::vector<Vec3> vertex_normal(mesh.positions.size());
  std::vector<Vec3> face_normal(n);
  for (std::size_t f = 0; f < n; ++f) {
    if (mesh.materials[f] >= first_cap_material) continue;
    const Triangle& t = mesh.triangles[f];
    // The cross product's length is twice the area: this is the area weighting.
    Vec3 a = cross(mesh.positions[t[1]] - mesh.positions[t[0]], mesh.positions[t[2]] - mesh.positions[t[0]]);
    face_normal[f] = normalized(a);
    for (std::uint32_t v : t) vertex_normal[v] = vertex_normal[v] + a;
  }
  for (Vec3& v : vertex_normal) v = normalized(v);
  const double min_cos = std::cos(crease_degrees * std::numbers::pi / 180.0);
  mesh.corner_normals.assign(3 * n, Vec3{});
  for (std::size_t f = 0; f < n; ++f) {
    if (mesh.materials[f] >= first_cap_material) continue;
    for (int c = 0; c < 3; ++c) {
      const Vec3& smooth = vertex_normal[mesh.triangles[f][c]];
      mesh.corner_normals[3 * f + c] = dot(smooth, face_normal[f]) >= min_cos ? smooth : face_normal[f];
    }
  }
  mesh.has_normals = true;
}

}  // namespace shardkit::fracture::detail
