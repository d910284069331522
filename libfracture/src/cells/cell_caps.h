// The caps of Voronoi cells: for each face between two cells, the part of its
// polygon inside the solid, triangulated once and used by both cells (reversed for
// the second), so the two parts meet with the same points and no gap or overlap.
//
// Which stretches of the face polygons' edges are inside comes from parity: every
// Voronoi vertex with a guard seed is outside the mesh, and walking along a Voronoi
// edge the inside flips at each point where a mesh triangle crosses it.
#pragma once

#include <array>
#include <vector>

#include "cell_clip.h"
#include "cell_points.h"
#include "voronoi_complex.h"

namespace shardkit::fracture::detail {

struct FaceCap {
  std::vector<std::array<PointKey, 3>> triangles;  // facing out of cell i, toward cell j
};

struct CellCaps {
  std::vector<FaceCap> faces;      // per face of the complex
  std::size_t parity_conflicts = 0;  // Voronoi vertices reached as both inside and outside
  std::size_t defects = 0;           // points the triangulations merged or added
};

// pieces: sorted by cell, cell_begin[i] the first of cell i (size cells + 1).
CellCaps build_cell_caps(const VoronoiComplex& complex, const std::vector<ClipPiece>& pieces,
                         const std::vector<std::size_t>& cell_begin, PointPositions& positions, const Parallel& parallel);

}  // namespace shardkit::fracture::detail
