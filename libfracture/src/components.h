// Splits a mesh into its solids: edge-connected shells, with each inner void shell
// (an inside-out shell enclosed by another) kept with the solid that encloses it.
#pragma once

#include <vector>

#include "mesh_topology.h"
#include "work_mesh.h"

namespace shardkit::fracture::detail {

struct Solids {
  std::vector<WorkMesh> meshes;  // each compacted, with `closed` set
  EdgeCounts edges;              // of the whole input mesh
  std::size_t flipped = 0;       // inside-out shells turned outward
  double volume = 0;             // signed sum over the shells (after flipping); 0 for one shell unless flipping
  bool whole = false;            // one solid that is the given mesh itself, unchanged (moved)
};

// When the mesh is closed, signed volumes and containment mean something: voids
// join their enclosing solid, and with flip_inside_out a negative shell that nothing
// encloses is turned outward. When it is not, every edge-connected surface is its
// own part.
// `parallel` splits the topology pass of one large mesh (the input's); `known` is the
// mesh's topology when the caller has it already.
Solids split_into_solids(WorkMesh mesh, bool flip_inside_out = false, const Parallel& parallel = Parallel(1),
                         Topology* known = nullptr);

}  // namespace shardkit::fracture::detail
