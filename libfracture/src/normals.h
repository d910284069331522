// Corner normals for meshes that come without any: smooth across soft edges, flat
// across creases, the way most viewers shade a mesh that has no normals.
#pragma once

#include "work_mesh.h"

namespace shardkit::fracture::detail {

// Area-weighted vertex normals; a corner whose face normal is more than
// crease_degrees away from its vertex normal takes the face normal instead.
void generate_corner_normals(WorkMesh& mesh, double crease_degrees = 45.0);

}  // namespace shardkit::fracture::detail
