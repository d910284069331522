#include "cap_triangulation.h"

#include <deque>

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

namespace shardkit::fracture::detail {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
constexpr std::uint32_t kUnset = 0xffffffffu;

struct FaceInfo {
  int nesting = -1;  // number of loop segments crossed from the outside; -1 = not yet reached
};

using Vb = CGAL::Triangulation_vertex_base_with_info_2<std::uint32_t, K>;
using Fbb = CGAL::Triangulation_face_base_with_info_2<FaceInfo, K>;
using Fb = CGAL::Constrained_triangulation_face_base_2<K, Fbb>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
// Exact_predicates_tag: constraints that cross (possible after rounding) are split at
// a computed point instead of failing.
using CDT = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::Exact_predicates_tag>;

// Breadth-first over faces; crossing a constrained edge adds one nesting level. This
// is the even-odd rule. CGAL 5.5 has no mark_domain_in_triangulation (it is 5.6+).
void mark_nesting(CDT& cdt) {
  std::deque<std::pair<CDT::Face_handle, int>> frontier{{cdt.infinite_face(), 0}};
  std::deque<std::pair<CDT::Face_handle, int>> next_level;
  while (!frontier.empty()) {
    while (!frontier.empty()) {
      auto [face, level] = frontier.front();
      frontier.pop_front();
      if (face->info().nesting != -1) continue;
      face->info().nesting = level;
      for (int i = 0; i < 3; ++i) {
        CDT::Face_handle n = face->neighbor(i);
        if (n->info().nesting != -1) continue;
        if (cdt.is_constrained(CDT::Edge(face, i))) next_level.push_back({n, level + 1});
        else frontier.push_back({n, level});
      }
    }
    std::swap(frontier, next_level);
  }
}

}  // namespace

CapTriangulation triangulate_cap(const std::vector<Vec2>& points,
                                 const std::vector<std::array<std::uint32_t, 2>>& segments) {
  CapTriangulation out;
  if (segments.size() < 3) return out;
  CDT cdt;
  std::vector<std::pair<K::Point_2, std::uint32_t>> with_info;
  with_info.reserve(points.size());
  for (std::uint32_t i = 0; i < points.size(); ++i) with_info.push_back({K::Point_2(points[i].x, points[i].y), i});
  cdt.insert(with_info.begin(), with_info.end());  // spatially sorted insertion

  std::vector<CDT::Vertex_handle> handle(points.size());
  for (CDT::Vertex_handle v : cdt.finite_vertex_handles()) handle[v->info()] = v;
  for (std::uint32_t i = 0; i < points.size(); ++i) {
    if (handle[i] != CDT::Vertex_handle()) continue;
    handle[i] = cdt.insert(K::Point_2(points[i].x, points[i].y));  // returns the existing vertex
    out.merged.push_back({i, handle[i]->info()});
  }
  for (const auto& s : segments) {
    if (handle[s[0]] != handle[s[1]]) cdt.insert_constraint(handle[s[0]], handle[s[1]]);
  }
  // Vertices CGAL created at crossings carry no index yet.
  for (CDT::Vertex_handle v : cdt.finite_vertex_handles()) {
    if (v->info() < points.size() && handle[v->info()] == v) continue;
    v->info() = static_cast<std::uint32_t>(points.size() + out.extra_points.size());
    out.extra_points.push_back({v->point().x(), v->point().y()});
  }
  mark_nesting(cdt);
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (f->info().nesting % 2 != 1) continue;
    out.triangles.push_back({f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()});
  }
  return out;
}

}  // namespace shardkit::fracture::detail
