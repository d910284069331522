// The attributes a part gets once cutting is done: flat normals and world-scale
// planar UVs on every cap, and, where the source had none, generated normals and
// (0, 0) UVs on the surface. Doing this at the end means cutting never carries
// attributes the source did not have.
#pragma once

#include <vector>

#include "shardkit/fracture/fracture.h"
#include "shardkit/parallel.h"
#include "work_mesh.h"

namespace shardkit::fracture::detail {

// Cap triangles carry material cap_base + the index of the plane that made them.
void complete_attributes(WorkMesh& mesh, std::uint32_t cap_base, const std::vector<Plane>& planes, double uv_scale,
                         const Parallel& parallel = Parallel(1));

// The cap UV axes for a plane: u = normalize(n x e), v = n x u, with n the unit
// normal and e the world axis least aligned with it. UV = (p.u, p.v) * scale, so the
// same world point gets the same UV on both sides of a crack.
struct CapFrame {
  Vec3 normal, u, v;
};
CapFrame cap_frame(const Plane& plane);

}  // namespace shardkit::fracture::detail
