#include "normals.h"

#include <cmath>
#include <numbers>

namespace shardkit::fracture::detail {

void generate_corner_normals(WorkMesh& mesh, double crease_degrees) {
  std::vector<Vec3> vertex_normal(mesh.positions.size());
  std::vector<Vec3> face_normal(mesh.triangles.size());
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    const Triangle& t = mesh.triangles[f];
    // The cross product's length is twice the area: this is the area weighting.
    Vec3 n = cross(mesh.positions[t[1]] - mesh.positions[t[0]], mesh.positions[t[2]] - mesh.positions[t[0]]);
    face_normal[f] = normalized(n);
    for (std::uint32_t v : t) vertex_normal[v] = vertex_normal[v] + n;
  }
  for (Vec3& n : vertex_normal) n = normalized(n);
  const double min_cos = std::cos(crease_degrees * std::numbers::pi / 180.0);
  mesh.corner_normals.resize(3 * mesh.triangles.size());
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    for (int c = 0; c < 3; ++c) {
      const Vec3& smooth = vertex_normal[mesh.triangles[f][c]];
      mesh.corner_normals[3 * f + c] = dot(smooth, face_normal[f]) >= min_cos ? smooth : face_normal[f];
    }
  }
  mesh.has_normals = true;
}

}  // namespace shardkit::fracture::detail
