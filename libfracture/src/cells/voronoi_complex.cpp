#include "voronoi_complex.h"

#include <algorithm>
#include <cmath>
#include <map>

#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_cell_base_with_info_3.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

namespace shardkit::fracture::detail {
namespace {

using IK = CGAL::Exact_predicates_inexact_constructions_kernel;
using EK = CGAL::Exact_predicates_exact_constructions_kernel;
using VertexBase = CGAL::Triangulation_vertex_base_with_info_3<std::uint32_t, IK>;
using CellBase = CGAL::Triangulation_cell_base_with_info_3<std::uint32_t, IK>;
using Tds = CGAL::Triangulation_data_structure_3<VertexBase, CellBase>;
using Delaunay = CGAL::Delaunay_triangulation_3<IK, Tds>;
constexpr std::uint32_t kNone = 0xffffffffu;

IK::Point_3 ik(const Vec3& p) { return {p.x, p.y, p.z}; }
EK::Point_3 ek(const Vec3& p) { return {p.x, p.y, p.z}; }

// Rounded from the exact value, so equal exact points give equal doubles whichever
// tetrahedron they came from.
Vec3 exact_circumcentre(const std::array<Vec3, 4>& p) {
  EK::Point_3 c = CGAL::circumcenter(ek(p[0]), ek(p[1]), ek(p[2]), ek(p[3]));
  return {CGAL::to_double(CGAL::exact(c.x())), CGAL::to_double(CGAL::exact(c.y())),
          CGAL::to_double(CGAL::exact(c.z()))};
}

std::array<std::uint32_t, 3> sorted3(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  std::array<std::uint32_t, 3> s{a, b, c};
  std::sort(s.begin(), s.end());
  return s;
}

// The guards: the corners of a cube three half-diagonals out from the box centre.
// A point of the box is within one half-diagonal h of the centre, so within 2h of any
// real seed, and at least (3*sqrt(3) - 1)h > 2h from every guard.
std::vector<Vec3> guard_seeds(const Vec3& lo, const Vec3& hi) {
  const Vec3 centre = (lo + hi) * 0.5;
  double h = 0.5 * length(hi - lo);
  if (!(h > 0)) h = 1;
  std::vector<Vec3> guards;
  for (int k = 0; k < 8; ++k)
    guards.push_back(centre + Vec3{k & 1 ? 3 * h : -3 * h, k & 2 ? 3 * h : -3 * h, k & 4 ? 3 * h : -3 * h});
  return guards;
}

// Seeds are inserted one at a time in their order: CGAL's range insertion sorts
// them spatially with a shuffle, and the triangulation of degenerate (co-spherical)
// seeds depends on insertion order.
void insert_seeds(Delaunay& dt, const std::vector<Vec3>& seeds) {
  Delaunay::Vertex_handle hint;
  for (std::uint32_t i = 0; i < seeds.size(); ++i) {
    hint = dt.insert(ik(seeds[i]), hint == Delaunay::Vertex_handle() ? Delaunay::Cell_handle() : hint->cell());
    hint->info() = i;
  }
}

// The third seed of the facet two cells share, besides i and j.
std::uint32_t third_seed(Delaunay::Cell_handle c, Delaunay::Cell_handle next, std::uint32_t i, std::uint32_t j) {
  const int opposite = c->index(next);
  for (int k = 0; k < 4; ++k) {
    if (k == opposite) continue;
    std::uint32_t s = c->vertex(k)->info();
    if (s != i && s != j) return s;
  }
  return kNone;
}

// The nearest real seed of p by a greedy walk over the Delaunay graph from `start`:
// while a neighbour is strictly nearer (exactly: compare_distance_to_point), move to
// the nearest such. Where p is not in s's cell, one of s's Delaunay neighbours' bisectors
// separates them, so the walk ends only at the nearest seed. Guards never need a
// visit: a point of the box is nearer every real seed than any guard.
std::uint32_t walk_to_nearest(const VoronoiComplex& vc, const IK::Point_3& p, std::uint32_t s) {
  while (true) {
    std::uint32_t best = s;
    for (std::uint32_t k : vc.neighbours[s])
      if (CGAL::compare_distance_to_point(p, ik(vc.seeds[k]), ik(vc.seeds[best])) == CGAL::SMALLER) best = k;
    if (best == s) return s;
    s = best;
  }
}

// Nearest seeds of every query, in blocks of consecutive queries (mesh order keeps the
// walks short), each block from its own start, so the answers do not depend on the
// thread count; they are exact, so they do not depend on the start either.
NearestSeeds nearest_seeds(const VoronoiComplex& vc, const std::vector<Vec3>& queries, const Parallel& parallel) {
  NearestSeeds nearest;
  nearest.seed.resize(queries.size());
  nearest.tie.assign(queries.size(), 0);
  if (vc.real_seeds == 0) return nearest;
  parallel.for_blocks(queries.size(), 4096, [&](std::size_t begin, std::size_t end) {
    std::uint32_t s = 0;
    for (std::size_t q = begin; q < end; ++q) {
      const IK::Point_3 p = ik(queries[q]);
      s = walk_to_nearest(vc, p, s);
      nearest.seed[q] = s;
      const IK::Point_3 ps = ik(vc.seeds[s]);
      for (std::uint32_t k : vc.neighbours[s])
        if (CGAL::compare_distance_to_point(p, ps, ik(vc.seeds[k])) == CGAL::EQUAL) nearest.tie[q] = 1;
    }
  });
  return nearest;
}

}  // namespace

std::uint32_t VoronoiComplex::find_edge(std::uint32_t a, std::uint32_t b, std::uint32_t c) const {
  const auto key = sorted3(a, b, c);
  auto it = std::lower_bound(edges.begin(), edges.end(), key, [](const Edge& e, const auto& k) { return e.seeds < k; });
  return it != edges.end() && it->seeds == key ? static_cast<std::uint32_t>(it - edges.begin()) : kNone;
}

std::uint32_t VoronoiComplex::find_face(std::uint32_t i, std::uint32_t j) const {
  if (i > j) std::swap(i, j);
  auto it = std::lower_bound(faces.begin(), faces.end(), std::pair{i, j},
                             [](const Face& f, const std::pair<std::uint32_t, std::uint32_t>& k) {
                               return std::pair{f.i, f.j} < k;
                             });
  return it != faces.end() && it->i == i && it->j == j ? static_cast<std::uint32_t>(it - faces.begin()) : kNone;
}

Plane VoronoiComplex::face_plane(std::uint32_t f) const {
  const Vec3 &si = seeds[faces[f].i], &sj = seeds[faces[f].j];
  const Vec3 n = sj - si, mid = (si + sj) * 0.5;
  return {n.x, n.y, n.z, -dot(n, mid)};
}

VoronoiComplex build_voronoi(const std::vector<Vec3>& real_seeds, const Vec3& box_min, const Vec3& box_max,
                             const std::vector<Vec3>& queries, NearestSeeds& nearest, const Parallel& parallel) {
  VoronoiComplex vc;
  vc.real_seeds = static_cast<std::uint32_t>(real_seeds.size());
  vc.seeds = real_seeds;
  for (const Vec3& g : guard_seeds(box_min, box_max)) vc.seeds.push_back(g);
  Delaunay dt;
  insert_seeds(dt, vc.seeds);

  // Voronoi vertices, numbered in the triangulation's (deterministic) cell order.
  std::vector<std::array<Vec3, 4>> corners;
  std::uint32_t next_id = 0;
  for (auto c = dt.finite_cells_begin(); c != dt.finite_cells_end(); ++c) {
    c->info() = next_id++;
    std::array<Vec3, 4> p;
    bool guarded = false;
    for (int k = 0; k < 4; ++k) {
      p[k] = vc.seeds[c->vertex(k)->info()];
      guarded |= c->vertex(k)->info() >= vc.real_seeds;
    }
    corners.push_back(p);
    vc.vertex_guarded.push_back(guarded);
  }
  vc.vertex_positions.resize(corners.size());
  parallel.for_each(corners.size(), [&](std::size_t v) { vc.vertex_positions[v] = exact_circumcentre(corners[v]); });

  for (auto f = dt.finite_facets_begin(); f != dt.finite_facets_end(); ++f) {
    Delaunay::Cell_handle c = f->first, n = c->neighbor(f->second);
    if (dt.is_infinite(c) || dt.is_infinite(n)) continue;
    std::uint32_t s[3], m = 0;
    for (int k = 0; k < 4; ++k)
      if (k != f->second) s[m++] = c->vertex(k)->info();
    vc.edges.push_back({sorted3(s[0], s[1], s[2]), c->info(), n->info()});
  }
  std::sort(vc.edges.begin(), vc.edges.end(), [](const auto& a, const auto& b) { return a.seeds < b.seeds; });

  vc.neighbours.resize(vc.real_seeds);
  vc.cell_faces.resize(vc.real_seeds);
  for (auto e = dt.finite_edges_begin(); e != dt.finite_edges_end(); ++e) {
    std::uint32_t i = e->first->vertex(e->second)->info(), j = e->first->vertex(e->third)->info();
    if (i >= vc.real_seeds || j >= vc.real_seeds) continue;
    if (i > j) std::swap(i, j);
    VoronoiComplex::Face face{i, j, {}, {}};
    std::vector<Delaunay::Cell_handle> ring;
    Delaunay::Cell_circulator start = dt.incident_cells(*e), cc = start;
    do ring.push_back(cc); while (++cc != start);
    // Orient the ring counter-clockwise about seeds[j] - seeds[i] (CGAL's circulator
    // has no documented sense): the sign of the first non-degenerate turn decides.
    const IK::Point_3 si = ik(vc.seeds[i]), sj = ik(vc.seeds[j]);
    CGAL::Orientation turn = CGAL::COPLANAR;
    for (std::size_t k = 0; k < ring.size() && turn == CGAL::COPLANAR; ++k) {
      std::uint32_t a = third_seed(ring[k], ring[(k + 1) % ring.size()], i, j);
      std::uint32_t b = third_seed(ring[(k + 1) % ring.size()], ring[(k + 2) % ring.size()], i, j);
      turn = CGAL::orientation(si, sj, ik(vc.seeds[a]), ik(vc.seeds[b]));
    }
    if (turn == CGAL::NEGATIVE) std::reverse(ring.begin(), ring.end());
    for (std::size_t k = 0; k < ring.size(); ++k) {
      Delaunay::Cell_handle c = ring[k], next = ring[(k + 1) % ring.size()];
      face.vertices.push_back(c->info());
      face.edges.push_back(vc.find_edge(i, j, third_seed(c, next, i, j)));
    }
    vc.faces.push_back(std::move(face));
  }
  std::sort(vc.faces.begin(), vc.faces.end(), [](const auto& a, const auto& b) { return std::pair{a.i, a.j} < std::pair{b.i, b.j}; });
  for (std::uint32_t f = 0; f < vc.faces.size(); ++f) {
    vc.neighbours[vc.faces[f].i].push_back(vc.faces[f].j);
    vc.neighbours[vc.faces[f].j].push_back(vc.faces[f].i);
    vc.cell_faces[vc.faces[f].i].push_back(f);
    vc.cell_faces[vc.faces[f].j].push_back(f);
  }
  for (auto& n : vc.neighbours) std::sort(n.begin(), n.end());
  for (std::uint32_t i = 0; i < vc.real_seeds; ++i)
    std::sort(vc.cell_faces[i].begin(), vc.cell_faces[i].end(),
              [&](std::uint32_t a, std::uint32_t b) { return vc.faces[a].i + vc.faces[a].j - i < vc.faces[b].i + vc.faces[b].j - i; });

  nearest = nearest_seeds(vc, queries, parallel);
  return vc;
}

}  // namespace shardkit::fracture::detail
