// Volume, centre of mass and inertia of a closed triangle mesh, by the divergence
// theorem: D. Eberly, "Polyhedral Mass Properties (Revisited)", 2002, which follows
// B. Mirtich, "Fast and Accurate Computation of Polyhedral Mass Properties", 1996.
#pragma once

#include <array>
#include <vector>

#include "shardkit/parallel.h"
#include "work_mesh.h"

namespace shardkit::fracture::detail {

struct MassProperties {
  double volume = 0;                 // signed: negative for an inside-out shell
  Vec3 centroid;                     // world space
  std::array<double, 9> inertia{};   // unit density, about the centroid, row-major
  double area = 0;
};

// Over the triangles `faces` (all when empty). Integrals are taken about the faces'
// bounding-box centre, so far-from-origin parts keep their precision.
// `parallel` splits large meshes into fixed blocks of faces (the result does not
// depend on the thread count).
MassProperties mass_properties(const std::vector<Vec3>& positions, const std::vector<Triangle>& triangles,
                               const std::vector<std::uint32_t>& faces = {}, const Parallel& parallel = Parallel(1));

// Signed volume only (cheaper), about `origin`.
// Large face sets are summed in fixed blocks, as mass_properties does.
double signed_volume(const std::vector<Vec3>& positions, const std::vector<Triangle>& triangles,
                     const std::vector<std::uint32_t>& faces, Vec3 origin, const Parallel& parallel = Parallel(1));

// Generalised winding number of a closed surface at point q (1 inside, 0 outside):
// A. Jacobson et al., "Robust Inside-Outside Segmentation using Generalized Winding
// Numbers", 2013, with the solid angle of Van Oosterom and Strackee, 1983.
double winding_number(const std::vector<Vec3>& positions, const std::vector<Triangle>& triangles,
                      const std::vector<std::uint32_t>& faces, Vec3 q);

}  // namespace shardkit::fracture::detail
