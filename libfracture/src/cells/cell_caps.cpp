#include "cell_caps.h"

#include <algorithm>
#include <deque>

#include "../cap_loops.h"
#include "../cap_triangulation.h"

namespace shardkit::fracture::detail {
namespace {

constexpr std::uint32_t kNone = 0xffffffffu;
using Segment = std::array<PointKey, 2>;

// The triangle points on each Voronoi edge, ordered from its `from` vertex to `to`.
std::vector<std::vector<PointKey>> points_on_edges(const VoronoiComplex& vc, const PointPositions& positions) {
  std::vector<std::vector<PointKey>> on(vc.edges.size());
  for (const auto& [key, p] : positions.triangle_points()) {
    const std::uint32_t e = vc.find_edge(key.v[2], key.v[3], key.v[4]);
    if (e != kNone) on[e].push_back(key);
  }
  for (std::size_t e = 0; e < on.size(); ++e) {
    if (on[e].size() < 2) continue;
    const Vec3 a = vc.vertex_positions[vc.edges[e].from], d = vc.vertex_positions[vc.edges[e].to] - a;
    std::vector<std::pair<double, PointKey>> ordered;
    for (const PointKey& k : on[e]) ordered.push_back({dot(positions.position(k) - a, d), k});
    std::sort(ordered.begin(), ordered.end());
    for (std::size_t q = 0; q < ordered.size(); ++q) on[e][q] = ordered[q].second;
  }
  return on;
}

// Inside (1) or outside (0) for every Voronoi vertex, by breadth-first parity from
// the guarded ones.
std::vector<std::uint8_t> vertex_inside(const VoronoiComplex& vc, const std::vector<std::vector<PointKey>>& on_edges,
                                        std::size_t& conflicts) {
  const std::size_t n = vc.vertex_positions.size();
  std::vector<std::vector<std::uint32_t>> around(n);
  for (std::uint32_t e = 0; e < vc.edges.size(); ++e) {
    around[vc.edges[e].from].push_back(e);
    around[vc.edges[e].to].push_back(e);
  }
  std::vector<std::uint8_t> inside(n, 0), known(n, 0);
  std::deque<std::uint32_t> queue;
  for (std::uint32_t v = 0; v < n; ++v)
    if (vc.vertex_guarded[v]) known[v] = 1, queue.push_back(v);
  while (!queue.empty()) {
    const std::uint32_t v = queue.front();
    queue.pop_front();
    for (std::uint32_t e : around[v]) {
      const std::uint32_t w = vc.edges[e].from == v ? vc.edges[e].to : vc.edges[e].from;
      const std::uint8_t status = inside[v] ^ static_cast<std::uint8_t>(on_edges[e].size() & 1);
      if (known[w]) {
        conflicts += inside[w] != status;
        continue;
      }
      known[w] = 1;
      inside[w] = status;
      queue.push_back(w);
    }
  }
  return inside;
}

// The loops bounding face f's cap, directed counter-clockwise about its normal.
std::vector<Segment> cap_loops(const VoronoiComplex& vc, std::uint32_t f, const std::vector<std::vector<PointKey>>& on_edges,
                               const std::vector<std::uint8_t>& inside, const std::vector<ClipPiece>& pieces,
                               const std::vector<std::size_t>& cell_begin) {
  const VoronoiComplex::Face& face = vc.faces[f];
  std::vector<Segment> segments;
  auto add = [&](const PointKey& a, const PointKey& b) {
    if (a != b) segments.push_back({a, b});
  };
  const std::size_t m = face.vertices.size();
  for (std::size_t k = 0; k < m; ++k) {
    const std::uint32_t from = face.vertices[k], to = face.vertices[(k + 1) % m], e = face.edges[k];
    if (e == kNone) continue;
    const std::vector<PointKey>& crossings = on_edges[e];
    const bool forward = vc.edges[e].from == from;
    bool in = inside[from];
    PointKey at = PointKey::voronoi_vertex(from);
    for (std::size_t q = 0; q < crossings.size(); ++q) {
      const PointKey& x = crossings[forward ? q : crossings.size() - 1 - q];
      if (in) add(at, x);
      in = !in;
      at = x;
    }
    if (in) add(at, PointKey::voronoi_vertex(to));
  }
  // The cell's surface edges on this face; the cap runs each one backwards.
  for (std::size_t p = cell_begin[face.i]; p < cell_begin[face.i + 1]; ++p) {
    const ClipPiece& piece = pieces[p];
    const std::size_t n = piece.points.size();
    for (std::size_t q = 0; q < n; ++q)
      if (piece.support[q] == static_cast<std::int32_t>(face.j)) add(piece.points[(q + 1) % n], piece.points[q]);
  }
  return segments;
}

struct FaceResult {
  FaceCap cap;
  std::vector<std::pair<PointKey, Vec3>> extras;
  std::size_t defects = 0;
};

FaceResult triangulate_face(const VoronoiComplex& vc, std::uint32_t f, const std::vector<Segment>& segments,
                            const PointPositions& positions) {
  FaceResult out;
  if (segments.empty()) return out;
  std::vector<PointKey> keys;
  for (const Segment& s : segments) keys.insert(keys.end(), s.begin(), s.end());
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  auto local = [&](const PointKey& k) {
    return static_cast<std::uint32_t>(std::lower_bound(keys.begin(), keys.end(), k) - keys.begin());
  };
  const VoronoiComplex::Face& face = vc.faces[f];
  const Vec3 n = vc.seeds[face.j] - vc.seeds[face.i], mid = (vc.seeds[face.i] + vc.seeds[face.j]) * 0.5;
  const Plane plane{n.x, n.y, n.z, -dot(n, mid)};
  const int axis = dominant_axis(plane);
  std::vector<Vec2> points;
  for (const PointKey& k : keys) points.push_back(project_to_plane_axes(positions.position(k), axis));
  std::vector<std::array<std::uint32_t, 2>> local_segments;
  for (const Segment& s : segments) local_segments.push_back({local(s[0]), local(s[1])});
  CapTriangulation cap = triangulate_cap(points, local_segments);
  out.defects = cap.extra_points.size() + cap.merged.size() + cap.split_segments.size();
  const int k1 = (axis + 1) % 3, k2 = (axis + 2) % 3;
  for (std::size_t x = 0; x < cap.extra_points.size(); ++x) {
    Vec3 p;
    p[k1] = cap.extra_points[x].x;
    p[k2] = cap.extra_points[x].y;
    p[axis] = -(n[k1] * p[k1] + n[k2] * p[k2] + plane.d) / n[axis];
    out.extras.push_back({PointKey::cap_extra(f, static_cast<std::uint32_t>(x)), p});
  }
  auto key_of = [&](std::uint32_t q) { return q < keys.size() ? keys[q] : out.extras[q - keys.size()].first; };
  for (const auto& t : cap.triangles) out.cap.triangles.push_back({key_of(t[0]), key_of(t[1]), key_of(t[2])});
  return out;
}

}  // namespace

CellCaps build_cell_caps(const VoronoiComplex& vc, const std::vector<ClipPiece>& pieces,
                         const std::vector<std::size_t>& cell_begin, PointPositions& positions, const Parallel& parallel) {
  CellCaps caps;
  const std::vector<std::vector<PointKey>> on_edges = points_on_edges(vc, positions);
  const std::vector<std::uint8_t> inside = vertex_inside(vc, on_edges, caps.parity_conflicts);
  std::vector<FaceResult> results(vc.faces.size());
  parallel.for_blocks(vc.faces.size(), 16, [&](std::size_t begin, std::size_t end) {
    for (std::size_t f = begin; f < end; ++f) {
      const auto segments = cap_loops(vc, static_cast<std::uint32_t>(f), on_edges, inside, pieces, cell_begin);
      results[f] = triangulate_face(vc, static_cast<std::uint32_t>(f), segments, positions);
    }
  });
  caps.faces.resize(vc.faces.size());
  for (std::size_t f = 0; f < results.size(); ++f) {
    for (const auto& [key, p] : results[f].extras) positions.add_cap_extra(key, p);
    caps.defects += results[f].defects;
    caps.faces[f] = std::move(results[f].cap);
  }
  return caps;
}

}  // namespace shardkit::fracture::detail
