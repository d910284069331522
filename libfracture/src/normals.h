// Corner normals for meshes that come without any: smooth across soft edges, flat
// across creases, the way most viewers shade a mesh that has no normals.
#pragma once

#include "shardkit/parallel.h"
#include "work_mesh.h"

namespace shardkit::fracture::detail {

// Area-weighted vertex normals over the triangles with material < first_cap_material
// (caps are flat and must not bend the surface's normals); a corner whose face normal
// is more than crease_degrees from its vertex normal takes the face normal. Cap
// corners are left for the caller.
// `parallel` splits large meshes (the result does not depend on the thread count).
void generate_corner_normals(WorkMesh& mesh, std::uint32_t first_cap_material, double crease_degrees = 45.0,
                             const Parallel& parallel = Parallel(1));

}  // namespace shardkit::fracture::detail
