// The Voronoi diagram of the seeds as plain arrays, from CGAL's 3D Delaunay
// triangulation (its dual): cells are seeds, faces are Delaunay edges, edges are
// Delaunay facets and vertices are Delaunay tetrahedra. No CGAL type leaves the .cpp.
//
// Eight guard seeds far outside the mesh (their cells never reach it) make the
// triangulation three-dimensional for any seed set and every real cell's face
// polygon finite, so no case needs the point at infinity.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "shardkit/fracture/fracture.h"
#include "shardkit/parallel.h"
#include "shardkit/vec.h"

namespace shardkit::fracture::detail {

struct VoronoiComplex {
  std::vector<Vec3> seeds;  // the real seeds, then the guards (index >= real_seeds)
  std::uint32_t real_seeds = 0;

  // Voronoi vertices: the exact circumcentres of the Delaunay tetrahedra, rounded
  // once, so every cell that meets one sees the same double.
  std::vector<Vec3> vertex_positions;
  std::vector<std::uint8_t> vertex_guarded;  // a guard is one of its seeds: outside the mesh

  // Voronoi edges: Delaunay facets between two tetrahedra, keyed by their sorted seeds.
  struct Edge {
    std::array<std::uint32_t, 3> seeds;
    std::uint32_t from, to;  // Voronoi vertices
  };
  std::vector<Edge> edges;  // sorted by seeds

  // Voronoi faces between two real seeds i < j: the polygon counter-clockwise about
  // seeds[j] - seeds[i] (outward of cell i); edge k runs from vertices[k] to vertices[k+1].
  struct Face {
    std::uint32_t i, j;
    std::vector<std::uint32_t> vertices, edges;
  };
  std::vector<Face> faces;  // sorted by (i, j)

  std::vector<std::vector<std::uint32_t>> neighbours;  // per real seed: real neighbours, ascending
  std::vector<std::vector<std::uint32_t>> cell_faces;  // per real seed: its faces, ascending

  // The edge with these seeds (any order), or UINT32_MAX.
  std::uint32_t find_edge(std::uint32_t a, std::uint32_t b, std::uint32_t c) const;
  std::uint32_t find_face(std::uint32_t i, std::uint32_t j) const;
  // The bisector face f lies on, its normal seeds[j] - seeds[i]: outward of cell i.
  Plane face_plane(std::uint32_t f) const;
};

// For each query point, its nearest real seed and whether another seed is exactly
// as near (the point lies on a Voronoi face).
struct NearestSeeds {
  std::vector<std::uint32_t> seed;
  std::vector<std::uint8_t> tie;
};

// seeds: distinct points. box_min/box_max: a box around the mesh and the seeds.
// queries: points whose nearest seeds are wanted (the mesh's vertices).
VoronoiComplex build_voronoi(const std::vector<Vec3>& seeds, const Vec3& box_min, const Vec3& box_max,
                             const std::vector<Vec3>& queries, NearestSeeds& nearest, const Parallel& parallel);

}  // namespace shardkit::fracture::detail
