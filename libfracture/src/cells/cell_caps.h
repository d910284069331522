// The caps of Voronoi cells: for each face between two cells, the part of its
// polygon inside the solid, triangulated once and used by both cells (reversed for
// the second), so the two parts meet with the same points and no gap or overlap.
//
// Which stretches of the face polygons' edges are inside comes from the mesh's
// winding number: every Voronoi vertex with a guard seed is outside (0), and walking
// along a Voronoi edge it steps by one at each mesh triangle crossing it. Overlapping
// solids wind twice and get their caps twice, as in plane mode, so volume is kept.
#pragma once

#include <array>
#include <vector>

#include "cell_clip.h"
#include "cell_points.h"
#include "voronoi_complex.h"

namespace shardkit::fracture::detail {

struct FaceCap {
  std::vector<std::array<PointKey, 3>> triangles;  // facing out of cell i, toward cell j
  // Loop segments the triangulation passes more points on (cut edges that cross where
  // the mesh intersects itself, or a point exactly on one): the surface edge beside it
  // must be split the same way, as the plane cutter does (apply_splits).
  struct Split {
    std::array<PointKey, 2> segment;  // as the cap runs
    std::vector<PointKey> inner;      // in order from segment[0]
  };
  std::vector<Split> splits;
};

struct CellCaps {
  std::vector<FaceCap> faces;      // per face of the complex
  std::vector<int> winding;           // the solid's winding number at each Voronoi vertex
  std::size_t winding_conflicts = 0;  // Voronoi vertices reached with two winding numbers
  std::size_t defects = 0;           // points the triangulations merged (not repaired)
  std::size_t open_chains = 0;       // an open surface's cut chains that do not close: uncapped
};

// pieces: sorted by cell, cell_begin[i] the first of cell i (size cells + 1). closed:
// the solid is closed (caps from winding numbers); else only cut loops that close
// within a face are capped.
CellCaps build_cell_caps(const VoronoiComplex& complex, const WorkMesh& mesh, const std::vector<ClipPiece>& pieces,
                         const std::vector<std::size_t>& cell_begin, bool closed, PointPositions& positions,
                         const Parallel& parallel);

}  // namespace shardkit::fracture::detail
