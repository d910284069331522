#include "cell_clip.h"

#include <algorithm>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

namespace shardkit::fracture::detail {
namespace {

using IK = CGAL::Exact_predicates_inexact_constructions_kernel;
using EK = CGAL::Exact_predicates_exact_constructions_kernel;

IK::Point_3 ik(const Vec3& p) { return {p.x, p.y, p.z}; }
EK::Point_3 ek(const Vec3& p) { return {p.x, p.y, p.z}; }

// A polygon point during clipping. Constructed points carry their exact value as a
// lazy CGAL point; mesh vertices are tested as doubles, which they exactly are.
struct ClipPoint {
  PointKey key;
  bool constructed = false;
  EK::Point_3 exact;
};

int side_from(CGAL::Comparison_result closer_to_cell) {
  return closer_to_cell == CGAL::SMALLER ? 1 : (closer_to_cell == CGAL::EQUAL ? 0 : -1);
}

}  // namespace

struct TriangleClipper::Impl {
  const VoronoiComplex& vc;
  const WorkMesh& mesh;
  // Lazy exact seeds, made on first use: lazy values are not shared between threads,
  // and each clipper belongs to one.
  std::vector<EK::Point_3> exact_seeds;
  std::vector<std::uint8_t> has_exact_seed;

  Impl(const VoronoiComplex& complex, const WorkMesh& m)
      : vc(complex), mesh(m), exact_seeds(complex.seeds.size()), has_exact_seed(complex.seeds.size(), 0) {}

  const EK::Point_3& seed(std::uint32_t s) {
    if (!has_exact_seed[s]) {
      exact_seeds[s] = ek(vc.seeds[s]);
      has_exact_seed[s] = 1;
    }
    return exact_seeds[s];
  }

  const EK::Point_3& exact(ClipPoint& p) {
    if (!p.constructed) {
      p.exact = ek(mesh.positions[p.key.v[1]]);
      p.constructed = true;
    }
    return p.exact;
  }

  // +1 nearer seed i than seed k, 0 as near, -1 farther.
  int side(ClipPoint& p, std::uint32_t i, std::uint32_t k) {
    if (p.key.kind() == PointKind::original)
      return side_from(CGAL::compare_distance_to_point(ik(mesh.positions[p.key.v[1]]), ik(vc.seeds[i]), ik(vc.seeds[k])));
    return side_from(CGAL::compare_distance_to_point(p.exact, seed(i), seed(k)));
  }

  // Where segment u-v meets the bisector of i and k: u + (v - u) * f(u) / (f(u) - f(v))
  // with f(x) = |x - s_i|^2 - |x - s_k|^2, exactly.
  EK::Point_3 crossing(ClipPoint& u, ClipPoint& v, std::uint32_t i, std::uint32_t k) {
    const EK::Point_3 &a = exact(u), &b = exact(v);
    EK::FT fa = CGAL::squared_distance(a, seed(i)) - CGAL::squared_distance(a, seed(k));
    EK::FT fb = CGAL::squared_distance(b, seed(i)) - CGAL::squared_distance(b, seed(k));
    return a + (b - a) * (fa / (fa - fb));
  }

  bool faces_toward(std::uint32_t t, std::uint32_t i, std::uint32_t k) const {
    const Triangle& tri = mesh.triangles[t];
    const Vec3 n = cross(mesh.positions[tri[1]] - mesh.positions[tri[0]], mesh.positions[tri[2]] - mesh.positions[tri[0]]);
    return dot(n, vc.seeds[k] - vc.seeds[i]) > 0;
  }

  // Clips the polygon to the half-space nearer seed i than seed k. Returns false when
  // nothing of positive area is left. reaches: set when the polygon touched the plane.
  bool clip_by(std::uint32_t t, std::uint32_t i, std::uint32_t k, std::vector<ClipPoint>& poly,
               std::vector<std::int32_t>& support, bool& reaches) {
    const std::size_t n = poly.size();
    std::vector<int> s(n);
    bool any_in = false, any_out = false, all_on = true;
    for (std::size_t q = 0; q < n; ++q) {
      s[q] = side(poly[q], i, k);
      any_in |= s[q] > 0;
      any_out |= s[q] < 0;
      all_on &= s[q] == 0;
    }
    reaches = any_out || !any_in;
    if (all_on) return faces_toward(t, i, k);  // lies in the bisector: it bounds the cell it faces away from
    if (!any_in) return false;
    if (!any_out) return true;
    std::vector<ClipPoint> out;
    std::vector<std::int32_t> out_support;
    const Triangle& tri = mesh.triangles[t];
    for (std::size_t q = 0; q < n; ++q) {
      const std::size_t r = (q + 1) % n;
      const std::int32_t sup = support[q];
      if (s[q] >= 0) {
        out.push_back(poly[q]);
        out_support.push_back(s[r] >= 0 || s[q] > 0 ? sup : static_cast<std::int32_t>(k));
      }
      if ((s[q] > 0 && s[r] < 0) || (s[q] < 0 && s[r] > 0)) {
        ClipPoint x;
        x.constructed = true;
        if (sup < 0) {
          const int e = -1 - sup;
          ClipPoint a{PointKey::original(tri[e]), false, {}}, b{PointKey::original(tri[(e + 1) % 3]), false, {}};
          if (tri[e] > tri[(e + 1) % 3]) std::swap(a, b);  // one canonical construction per edge point
          x.key = PointKey::edge_point(tri[e], tri[(e + 1) % 3], i, k);
          x.exact = crossing(a, b, i, k);
        } else {
          x.key = PointKey::triangle_point(t, i, static_cast<std::uint32_t>(sup), k);
          x.exact = crossing(poly[q], poly[r], i, k);
        }
        out.push_back(std::move(x));
        out_support.push_back(s[q] > 0 ? static_cast<std::int32_t>(k) : sup);
      }
    }
    poly = std::move(out);
    support = std::move(out_support);
    return poly.size() >= 3;
  }

  void clip(std::uint32_t t, std::vector<std::uint32_t> start, std::vector<ClipPiece>& out) {
    std::sort(start.begin(), start.end());
    start.erase(std::unique(start.begin(), start.end()), start.end());
    std::vector<std::uint32_t> queue = start, seen = start;
    for (std::size_t head = 0; head < queue.size(); ++head) {
      const std::uint32_t i = queue[head];
      const Triangle& tri = mesh.triangles[t];
      std::vector<ClipPoint> poly;
      for (int c = 0; c < 3; ++c) poly.push_back({PointKey::original(tri[c]), false, {}});
      std::vector<std::int32_t> support{-1, -2, -3};
      std::vector<std::uint32_t> reached;
      bool alive = true;
      for (std::uint32_t k : vc.neighbours[i]) {
        bool reaches = false;
        alive = clip_by(t, i, k, poly, support, reaches);
        if (reaches) reached.push_back(k);
        if (!alive) break;
      }
      if (!alive) continue;
      ClipPiece piece{i, t, {}, std::move(support)};
      for (const ClipPoint& p : poly) piece.points.push_back(p.key);
      out.push_back(std::move(piece));
      for (std::uint32_t k : reached)
        if (std::find(seen.begin(), seen.end(), k) == seen.end()) {
          seen.push_back(k);
          queue.push_back(k);
        }
    }
  }
};

TriangleClipper::TriangleClipper(const VoronoiComplex& complex, const WorkMesh& mesh)
    : impl_(std::make_unique<Impl>(complex, mesh)) {}
TriangleClipper::~TriangleClipper() = default;
void TriangleClipper::clip(std::uint32_t t, std::vector<std::uint32_t> start, std::vector<ClipPiece>& out) {
  impl_->clip(t, std::move(start), out);
}

}  // namespace shardkit::fracture::detail
