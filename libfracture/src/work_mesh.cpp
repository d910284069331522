#include "work_mesh.h"

#include "first_use.h"

namespace shardkit::fracture::detail {

WorkMesh extract_triangles(const WorkMesh& from, const std::vector<std::uint32_t>& faces, const Parallel& parallel) {
  const bool all = faces.empty();
  const std::size_t n = all ? from.triangles.size() : faces.size();
  auto face = [&](std::size_t i) { return all ? i : std::size_t{faces[i]}; };
  const FirstUse use =
      first_use_order(3 * n, [&](std::size_t k) { return from.triangles[face(k / 3)][k % 3]; }, from.positions.size());
  WorkMesh out;
  out.has_normals = from.has_normals;
  out.has_uvs = from.has_uvs;
  out.cut_by = from.cut_by;
  out.positions.resize(use.order.size());
  out.on_planes.resize(use.order.size());
  out.triangles.resize(n);
  out.materials.resize(n);
  if (out.has_normals) out.corner_normals.resize(3 * n);
  if (out.has_uvs) out.corner_uvs.resize(3 * n);
  parallel.for_blocks(use.order.size(), kFacesPerBlock, [&](std::size_t b, std::size_t e) {
    for (std::size_t i = b; i < e; ++i) {
      out.positions[i] = from.positions[use.order[i]];
      out.on_planes[i] = from.on_planes[use.order[i]];
    }
  });
  parallel.for_blocks(n, kFacesPerBlock, [&](std::size_t b, std::size_t e) {
    for (std::size_t i = b; i < e; ++i) {
      const std::size_t f = face(i);
      out.materials[i] = from.materials[f];
      for (int c = 0; c < 3; ++c) {
        out.triangles[i][c] = use.renumber[from.triangles[f][c]];
        if (out.has_normals) out.corner_normals[3 * i + c] = from.corner_normals[3 * f + c];
        if (out.has_uvs) out.corner_uvs[3 * i + c] = from.corner_uvs[3 * f + c];
      }
    }
  });
  return out;
}

}  // namespace shardkit::fracture::detail
