// The cutter's working mesh: the data model's Mesh plus what cutting needs to know
// about each vertex (which planes it was constructed on) and each part (which planes
// made it). Private to libfracture.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "shardkit/model.h"
#include "shardkit/parallel.h"

namespace shardkit::fracture::detail {

constexpr std::uint32_t kNoPlane = 0xffffffffu;

// The fixed block of faces (or vertices) that the passes over one large mesh are cut
// into: validation, sums, normals, copies (design.md, "Determinism").
constexpr std::size_t kFacesPerBlock = std::size_t{1} << 16;

// The canonical ids of the planes a constructed vertex lies on by construction. Its
// rounded coordinates may sit a hair off those planes; cutting by the same plane
// again must still see it as "on", so the sign test consults this first.
struct OnPlanes {
  std::array<std::uint32_t, 2> ids{kNoPlane, kNoPlane};
  bool has(std::uint32_t id) const { return ids[0] == id || ids[1] == id; }
  void add(std::uint32_t id) {
    if (has(id)) return;
    if (ids[0] == kNoPlane) ids[0] = id;
    else if (ids[1] == kNoPlane) ids[1] = id;
  }
};

using Triangle = std::array<std::uint32_t, 3>;

struct WorkMesh {
  std::vector<Vec3> positions;
  std::vector<OnPlanes> on_planes;          // one per position
  std::vector<Triangle> triangles;
  std::vector<std::uint32_t> materials;     // one per triangle
  std::vector<Vec3> corner_normals;         // 3 per triangle, or empty
  std::vector<Vec2> corner_uvs;             // 3 per triangle, or empty
  std::vector<std::uint32_t> cut_by;        // indices of the settings' planes that split it
  bool has_normals = false;
  bool has_uvs = false;
  bool closed = false;  // every edge shared by two opposite triangles (set by split_into_solids)

  std::size_t triangle_count() const { return triangles.size(); }
};

// Appends triangle t of `from` (with its corner attributes) to `to`.
inline void copy_triangle(const WorkMesh& from, std::size_t t, WorkMesh& to) {
  to.triangles.push_back(from.triangles[t]);
  to.materials.push_back(from.materials[t]);
  if (from.has_normals)
    for (int c = 0; c < 3; ++c) to.corner_normals.push_back(from.corner_normals[3 * t + c]);
  if (from.has_uvs)
    for (int c = 0; c < 3; ++c) to.corner_uvs.push_back(from.corner_uvs[3 * t + c]);
}

// A mesh made of the triangles `faces` of `from` (all of them when empty), with only
// the vertices they use, renumbered in order of first use.
// `parallel` splits a large mesh (the result does not depend on the thread count).
WorkMesh extract_triangles(const WorkMesh& from, const std::vector<std::uint32_t>& faces,
                           const Parallel& parallel = Parallel(1));

}  // namespace shardkit::fracture::detail
