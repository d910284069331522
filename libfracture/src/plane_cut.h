// Splits a WorkMesh by one plane and closes both sides with caps.
//
// Topology comes from exact signs only: a triangle is split where its vertices lie
// strictly on opposite sides, each crossing edge gets exactly one new vertex that
// both of its triangles share, and vertices exactly on the plane are used as they
// are. Rounding of the new points can therefore never open a seam.
#pragma once

#include "shardkit/parallel.h"

#include "shardkit/fracture/fracture.h"
#include "work_mesh.h"

namespace shardkit::fracture::detail {

struct CapStyle {
  std::uint32_t material = 0;  // material index of this plane's cap triangles
};

struct CutResult {
  bool crossed = false;      // false: the mesh lies on one side (touching allowed), untouched
  WorkMesh positive;         // A*x+B*y+C*z+D >= 0 side, with every vertex of the cut
  WorkMesh negative;
  std::size_t open_chains = 0;   // cut chains that end on an open boundary: not capped
  std::size_t cap_defects = 0;   // points the cap triangulation had to add (crossing loops)
  std::size_t positive_loops = 0, negative_loops = 0;  // closed cut loops capped on each side
  double cut_ms = 0, cap_ms = 0;
};

// plane_id: canonical id of the plane (equal for identical planes); plane_index: its
// position in the settings, recorded in cut_by.
// `parallel` splits the sides' classification of a large mesh.
CutResult cut_by_plane(const WorkMesh& mesh, const Plane& plane, std::uint32_t plane_id,
                       std::uint32_t plane_index, const CapStyle& style, const Parallel& parallel = Parallel(1));

}  // namespace shardkit::fracture::detail
