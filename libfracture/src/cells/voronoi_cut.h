// Solids cut into Voronoi cells: each solid's piece of the surface in each cell plus
// its caps, as one WorkMesh per (solid, cell) that has any (not yet split into
// connected pieces). Each input solid is cut on its own, as plane mode cuts each
// part, so overlapping solids stay separate parts.
#pragma once

#include <functional>
#include <vector>

#include "shardkit/fracture/fracture.h"
#include "shardkit/parallel.h"
#include "../work_mesh.h"

namespace shardkit::fracture::detail {

struct CellMeshes {
  std::vector<WorkMesh> cells;                       // by solid, then seed
  std::vector<std::uint32_t> cell_seeds;             // the seed of each
  // Per cell, the planes its caps lie on: cap triangles carry material cap_base + k
  // for planes[k]; faces[k] names the face (the same number in both cells).
  std::vector<std::vector<Plane>> cap_planes;
  std::vector<std::vector<std::uint32_t>> cap_faces;
  std::vector<std::array<std::uint32_t, 2>> face_seeds;  // per face number: its two seeds
  std::vector<Plane> face_planes;                        // per face number: its bisector
  std::vector<std::uint8_t> seed_inside;  // per seed: inside some closed solid
  std::size_t winding_conflicts = 0, cap_defects = 0;
  std::size_t open_chains = 0;  // open surfaces' cut chains left uncapped
  std::vector<std::pair<std::string, double>> timings_ms;
};

// seeds: distinct. Each is moved by 2^-40 of the mesh-and-seeds box's diagonal before
// the diagram is built, so no exact tie with the mesh is left (voronoi_cut.cpp,
// untied); face_planes are the moved seeds' bisectors. Closed solids get caps; open
// surfaces are cut as surfaces, capped where a cut loop closes within a face.
// progress (may be empty) hears (steps done, steps) as the solids' phases finish.
CellMeshes cut_into_cells(const std::vector<WorkMesh>& solids, const std::vector<Vec3>& seeds, std::uint32_t cap_base,
                          const Parallel& parallel,
                          const std::function<void(std::size_t, std::size_t)>& progress = {});

}  // namespace shardkit::fracture::detail
