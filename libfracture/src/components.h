// Splits a mesh into its solids: edge-connected shells, with each inner void shell
// (an inside-out shell enclosed by another) kept with the solid that encloses it.
#pragma once

#include <vector>

#include "work_mesh.h"

namespace shardkit::fracture::detail {

// closed_input: the shells are closed, so signed volumes and containment mean
// something. For an open input every edge-connected surface is its own part.
std::vector<WorkMesh> split_into_solids(const WorkMesh& mesh, bool closed_input);

// Flips closed shells that are inside out (negative volume) and not enclosed by
// another shell, so every solid has positive volume. Returns how many it flipped.
std::size_t orient_outward(WorkMesh& mesh);

}  // namespace shardkit::fracture::detail
