#include "cap_triangulation.h"

#include <algorithm>
#include <deque>
#include <limits>

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Constrained_triangulation_plus_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

namespace shardkit::fracture::detail {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
constexpr int kUnreached = std::numeric_limits<int>::min();

struct FaceInfo {
  int winding = kUnreached;
};

using Vb = CGAL::Triangulation_vertex_base_with_info_2<std::uint32_t, K>;
using Fbb = CGAL::Triangulation_face_base_with_info_2<FaceInfo, K>;
using Fb = CGAL::Constrained_triangulation_face_base_2<K, Fbb>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
// Exact_predicates_tag: constraints that cross are split at a computed point instead
// of failing; the _plus_ hierarchy tells which input segment passes where.
using CDT = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::Exact_predicates_tag>;
using CDTPlus = CGAL::Constrained_triangulation_plus_2<CDT>;

using DirectedEdge = std::pair<std::uint32_t, std::uint32_t>;

// Net number of times the loops run p -> q (negative: q -> p).
class EdgeCounts {
 public:
  void add(std::uint32_t p, std::uint32_t q) { counts_.push_back(p < q ? std::pair{DirectedEdge{p, q}, 1} : std::pair{DirectedEdge{q, p}, -1}); }
  void finish() { std::sort(counts_.begin(), counts_.end()); }
  int net(std::uint32_t p, std::uint32_t q) const {
    DirectedEdge key = p < q ? DirectedEdge{p, q} : DirectedEdge{q, p};
    auto it = std::lower_bound(counts_.begin(), counts_.end(), std::pair{key, std::numeric_limits<int>::min()});
    int total = 0;
    for (; it != counts_.end() && it->first == key; ++it) total += it->second;
    return p < q ? total : -total;
  }

 private:
  std::vector<std::pair<DirectedEdge, int>> counts_;
};

// Breadth-first from the infinite face. A face lies left of each of its edges
// p -> q (CGAL faces are counter-clockwise), so stepping across to the neighbour on
// the right subtracts the loops' net count along p -> q.
void mark_winding(CDTPlus& cdt, const EdgeCounts& counts) {
  std::deque<CDTPlus::Face_handle> queue{cdt.infinite_face()};
  cdt.infinite_face()->info().winding = 0;
  while (!queue.empty()) {
    CDTPlus::Face_handle face = queue.front();
    queue.pop_front();
    for (int i = 0; i < 3; ++i) {
      CDTPlus::Face_handle next = face->neighbor(i);
      if (next->info().winding != kUnreached) continue;
      int step = 0;
      if (face->is_constrained(i)) {
        auto p = face->vertex(CDTPlus::ccw(i)), q = face->vertex(CDTPlus::cw(i));
        if (!cdt.is_infinite(p) && !cdt.is_infinite(q)) step = counts.net(p->info(), q->info());
      }
      next->info().winding = face->info().winding - step;
      queue.push_back(next);
    }
  }
}

}  // namespace

CapTriangulation triangulate_cap(const std::vector<Vec2>& points,
                                 const std::vector<std::array<std::uint32_t, 2>>& segments) {
  CapTriangulation out;
  if (segments.size() < 3) return out;
  CDTPlus cdt;
  // Loop points come in roughly loop order, so each insertion starts its point
  // location from the previous vertex.
  std::vector<CDTPlus::Vertex_handle> handle(points.size());
  CDTPlus::Face_handle hint;
  for (std::uint32_t i = 0; i < points.size(); ++i) {
    const std::size_t before = cdt.number_of_vertices();
    handle[i] = cdt.insert(K::Point_2(points[i].x, points[i].y), hint);
    hint = handle[i]->face();
    if (cdt.number_of_vertices() > before) handle[i]->info() = i;
    else out.merged.push_back({i, handle[i]->info()});  // the point was there already
  }
  std::vector<std::pair<std::size_t, CDTPlus::Constraint_id>> constraints;
  for (std::size_t s = 0; s < segments.size(); ++s) {
    auto a = handle[segments[s][0]], b = handle[segments[s][1]];
    if (a != b) constraints.push_back({s, cdt.insert_constraint(a, b)});
  }
  // Vertices CGAL created at crossings carry no index yet.
  for (CDTPlus::Vertex_handle v : cdt.finite_vertex_handles()) {
    if (v->info() < points.size() && handle[v->info()] == v) continue;
    v->info() = static_cast<std::uint32_t>(points.size() + out.extra_points.size());
    out.extra_points.push_back({v->point().x(), v->point().y()});
  }
  EdgeCounts counts;
  for (const auto& [s, cid] : constraints) {
    std::vector<std::uint32_t> chain;
    for (auto v = cdt.vertices_in_constraint_begin(cid); v != cdt.vertices_in_constraint_end(cid); ++v)
      chain.push_back((*v)->info());
    if (chain.front() != handle[segments[s][0]]->info()) std::reverse(chain.begin(), chain.end());
    for (std::size_t k = 0; k + 1 < chain.size(); ++k) counts.add(chain[k], chain[k + 1]);
    if (chain.size() > 2)
      out.split_segments.push_back({chain.front(), chain.back(), {chain.begin() + 1, chain.end() - 1}});
  }
  counts.finish();
  mark_winding(cdt, counts);
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    int w = f->info().winding;
    std::array<std::uint32_t, 3> t{f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()};
    if (w < 0) std::swap(t[1], t[2]);
    for (int copy = 0; copy < std::abs(w); ++copy) out.triangles.push_back(t);
  }
  return out;
}

}  // namespace shardkit::fracture::detail
