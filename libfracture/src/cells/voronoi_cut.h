// A mesh cut into Voronoi cells: each cell's piece of the surface plus its caps, as
// one WorkMesh per cell (not yet split into connected solids).
#pragma once

#include <vector>

#include "shardkit/fracture/fracture.h"
#include "shardkit/parallel.h"
#include "../work_mesh.h"

namespace shardkit::fracture::detail {

struct CellMeshes {
  std::vector<WorkMesh> cells;                       // one per seed, in seed order (may be empty)
  // Per cell, the planes its caps lie on: cap triangles carry material cap_base + k
  // for planes[k]; faces[k] names the face (the same number in both cells).
  std::vector<std::vector<Plane>> cap_planes;
  std::vector<std::vector<std::uint32_t>> cap_faces;
  std::vector<std::array<std::uint32_t, 2>> face_seeds;  // per face number: its two seeds
  std::size_t parity_conflicts = 0, cap_defects = 0;
  std::vector<std::pair<std::string, double>> timings_ms;
};

// seeds: distinct; capped: build caps (a closed input). The box must hold the mesh
// and the seeds.
CellMeshes cut_into_cells(const WorkMesh& mesh, const std::vector<Vec3>& seeds, bool capped, std::uint32_t cap_base,
                          const Parallel& parallel);

}  // namespace shardkit::fracture::detail
