#include "work_mesh.h"

namespace shardkit::fracture::detail {

WorkMesh extract_triangles(const WorkMesh& from, const std::vector<std::uint32_t>& faces) {
  const bool all = faces.empty();
  const std::size_t n = all ? from.triangles.size() : faces.size();
  WorkMesh out;
  out.has_normals = from.has_normals;
  out.has_uvs = from.has_uvs;
  out.cut_by = from.cut_by;
  out.triangles.resize(n);
  out.materials.resize(n);
  if (out.has_normals) out.corner_normals.resize(3 * n);
  if (out.has_uvs) out.corner_uvs.resize(3 * n);
  std::vector<std::uint32_t> renumber(from.positions.size(), kNoPlane);
  out.positions.reserve(from.positions.size());
  out.on_planes.reserve(from.positions.size());
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t f = all ? i : faces[i];
    out.materials[i] = from.materials[f];
    for (int c = 0; c < 3; ++c) {
      if (out.has_normals) out.corner_normals[3 * i + c] = from.corner_normals[3 * f + c];
      if (out.has_uvs) out.corner_uvs[3 * i + c] = from.corner_uvs[3 * f + c];
      const std::uint32_t v = from.triangles[f][c];
      std::uint32_t& r = renumber[v];
      if (r == kNoPlane) {
        r = static_cast<std::uint32_t>(out.positions.size());
        out.positions.push_back(from.positions[v]);
        out.on_planes.push_back(from.on_planes[v]);
      }
      out.triangles[i][c] = r;
    }
  }
  return out;
}

}  // namespace shardkit::fracture::detail
