#include "work_mesh.h"

namespace shardkit::fracture::detail {

WorkMesh extract_triangles(const WorkMesh& from, const std::vector<std::uint32_t>& faces) {
  WorkMesh out;
  out.has_normals = from.has_normals;
  out.has_uvs = from.has_uvs;
  out.cut_by = from.cut_by;
  std::vector<std::uint32_t> renumber(from.positions.size(), kNoPlane);
  out.triangles.reserve(faces.size());
  for (std::uint32_t f : faces) {
    copy_triangle(from, f, out);
    for (std::uint32_t& v : out.triangles.back()) {
      std::uint32_t& r = renumber[v];
      if (r == kNoPlane) {
        r = static_cast<std::uint32_t>(out.positions.size());
        out.positions.push_back(from.positions[v]);
        out.on_planes.push_back(from.on_planes[v]);
      }
      v = r;
    }
  }
  return out;
}

}  // namespace shardkit::fracture::detail
