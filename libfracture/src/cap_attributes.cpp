#include "cap_attributes.h"

#include <cmath>

#include "normals.h"

namespace shardkit::fracture::detail {

CapFrame cap_frame(const Plane& plane) {
  CapFrame f;
  f.normal = normalized(Vec3{plane.a, plane.b, plane.c});
  int ref = 0;
  for (int k = 1; k < 3; ++k)
    if (std::fabs(f.normal[k]) < std::fabs(f.normal[ref])) ref = k;
  Vec3 e{};
  e[ref] = 1;
  f.u = normalized(cross(f.normal, e));
  f.v = cross(f.normal, f.u);
  return f;
}

void complete_attributes(WorkMesh& mesh, std::uint32_t cap_base, const std::vector<Plane>& planes, double uv_scale,
                         const Parallel& parallel) {
  const std::size_t n = mesh.triangles.size();
  if (!mesh.has_normals) generate_corner_normals(mesh, cap_base, 45.0, parallel);
  if (!mesh.has_uvs) {
    mesh.corner_uvs.assign(3 * n, Vec2{});
    mesh.has_uvs = true;
  }
  std::vector<CapFrame> frames;
  frames.reserve(planes.size());
  for (const Plane& p : planes) frames.push_back(cap_frame(p));
  for (std::size_t t = 0; t < n; ++t) {
    if (mesh.materials[t] < cap_base) continue;
    const CapFrame& f = frames[mesh.materials[t] - cap_base];
    const Triangle& tri = mesh.triangles[t];
    // Outward is the side the triangle's winding faces (a cap in an inside-out lobe
    // of a self-intersecting mesh faces the other way, consistently with its lobe).
    Vec3 area = cross(mesh.positions[tri[1]] - mesh.positions[tri[0]], mesh.positions[tri[2]] - mesh.positions[tri[0]]);
    Vec3 normal = dot(area, f.normal) < 0 ? -f.normal : f.normal;
    for (int c = 0; c < 3; ++c) {
      const Vec3& p = mesh.positions[tri[c]];
      mesh.corner_normals[3 * t + c] = normal;
      mesh.corner_uvs[3 * t + c] = {dot(p, f.u) * uv_scale, dot(p, f.v) * uv_scale};
    }
  }
}

}  // namespace shardkit::fracture::detail
