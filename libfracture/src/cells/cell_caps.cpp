#include "cell_caps.h"

#include <algorithm>
#include <cstdlib>
#include <deque>

#include "../cap_loops.h"
#include "../cap_triangulation.h"
#include "../loop_chains.h"

namespace shardkit::fracture::detail {
namespace {

constexpr std::uint32_t kNone = 0xffffffffu;
using Segment = std::array<PointKey, 2>;

// A mesh triangle crossing a Voronoi edge, and how the winding number of the mesh
// changes there walking from the edge's `from` vertex to its `to`: -1 leaving (the
// triangle faces that way), +1 entering.
struct Crossing {
  PointKey key;
  int delta;
};

// The crossings on each Voronoi edge, ordered from its `from` vertex to `to`.
std::vector<std::vector<Crossing>> crossings_on_edges(const VoronoiComplex& vc, const WorkMesh& mesh,
                                                      const PointPositions& positions) {
  std::vector<std::vector<std::pair<double, Crossing>>> on(vc.edges.size());
  for (const auto& [key, p] : positions.triangle_points()) {
    const std::uint32_t e = vc.find_edge(key.v[2], key.v[3], key.v[4]);
    if (e == kNone) continue;
    const Vec3 a = vc.vertex_positions[vc.edges[e].from], d = vc.vertex_positions[vc.edges[e].to] - a;
    const Triangle& t = mesh.triangles[key.v[1]];
    const Vec3 n = cross(mesh.positions[t[1]] - mesh.positions[t[0]], mesh.positions[t[2]] - mesh.positions[t[0]]);
    const double along = dot(n, d);
    if (along == 0) continue;  // the edge lies in the triangle's plane: it crosses nothing
    on[e].push_back({dot(p - a, d), {key, along > 0 ? -1 : 1}});
  }
  std::vector<std::vector<Crossing>> ordered(vc.edges.size());
  for (std::size_t e = 0; e < on.size(); ++e) {
    std::sort(on[e].begin(), on[e].end(), [](const auto& x, const auto& y) {
      return x.first != y.first ? x.first < y.first : x.second.key < y.second.key;
    });
    for (const auto& [t, c] : on[e]) ordered[e].push_back(c);
  }
  return ordered;
}

int net_change(const std::vector<Crossing>& crossings) {
  int sum = 0;
  for (const Crossing& c : crossings) sum += c.delta;
  return sum;
}

// The mesh's winding number at every Voronoi vertex, breadth first from the guarded
// ones (0: outside). Where the mesh is not a proper solid, a vertex can be reached
// with two numbers: counted as a conflict, the first kept.
std::vector<int> vertex_winding(const VoronoiComplex& vc, const std::vector<std::vector<Crossing>>& on_edges,
                                std::size_t& conflicts) {
  const std::size_t n = vc.vertex_positions.size();
  std::vector<std::vector<std::uint32_t>> around(n);
  for (std::uint32_t e = 0; e < vc.edges.size(); ++e) {
    around[vc.edges[e].from].push_back(e);
    around[vc.edges[e].to].push_back(e);
  }
  std::vector<int> winding(n, 0);
  std::vector<std::uint8_t> known(n, 0);
  std::deque<std::uint32_t> queue;
  for (std::uint32_t v = 0; v < n; ++v)
    if (vc.vertex_guarded[v]) known[v] = 1, queue.push_back(v);
  while (!queue.empty()) {
    const std::uint32_t v = queue.front();
    queue.pop_front();
    for (std::uint32_t e : around[v]) {
      const bool forward = vc.edges[e].from == v;
      const std::uint32_t w = forward ? vc.edges[e].to : vc.edges[e].from;
      const int change = net_change(on_edges[e]);
      const int number = winding[v] + (forward ? change : -change);
      if (known[w]) {
        conflicts += winding[w] != number;
        continue;
      }
      known[w] = 1;
      winding[w] = number;
      queue.push_back(w);
    }
  }
  return winding;
}

// Cell face.i's surface edges on face f, as its cap runs them (each one backwards).
std::vector<Segment> cut_edges(const VoronoiComplex& vc, std::uint32_t f, const std::vector<ClipPiece>& pieces,
                               const std::vector<std::size_t>& cell_begin) {
  const VoronoiComplex::Face& face = vc.faces[f];
  std::vector<Segment> segments;
  for (std::size_t p = cell_begin[face.i]; p < cell_begin[face.i + 1]; ++p) {
    const ClipPiece& piece = pieces[p];
    const std::size_t n = piece.points.size();
    for (std::size_t q = 0; q < n; ++q)
      if (piece.support[q] == static_cast<std::int32_t>(face.j) && piece.points[q] != piece.points[(q + 1) % n])
        segments.push_back({piece.points[(q + 1) % n], piece.points[q]});
  }
  return segments;
}

// An open surface's cap on a face: the cut edges that chain into closed loops within
// the face, as plane mode caps only the loops that close. A chain that runs off the
// surface's boundary (or on into the next face) is left uncapped and counted.
std::vector<Segment> closed_cut_loops(std::vector<Segment> edges, std::size_t& open_chains) {
  std::size_t loops = 0;
  return closed_loops(std::move(edges), open_chains, loops);
}

// The loops bounding face f's cap, directed counter-clockwise about its normal; a
// stretch where the mesh winds w times around is there w times (reversed for w < 0),
// as the plane cutter's caps are (cap_triangulation.h).
std::vector<Segment> cap_loops(const VoronoiComplex& vc, std::uint32_t f, const std::vector<std::vector<Crossing>>& on_edges,
                               const std::vector<int>& winding, const std::vector<ClipPiece>& pieces,
                               const std::vector<std::size_t>& cell_begin) {
  const VoronoiComplex::Face& face = vc.faces[f];
  std::vector<Segment> segments;
  auto add = [&](const PointKey& a, const PointKey& b, int times) {
    if (a == b) return;
    for (int k = 0; k < std::abs(times); ++k) segments.push_back(times > 0 ? Segment{a, b} : Segment{b, a});
  };
  const std::size_t m = face.vertices.size();
  for (std::size_t k = 0; k < m; ++k) {
    const std::uint32_t from = face.vertices[k], to = face.vertices[(k + 1) % m], e = face.edges[k];
    if (e == kNone) continue;
    const std::vector<Crossing>& crossings = on_edges[e];
    const bool forward = vc.edges[e].from == from;
    int w = winding[from];
    PointKey at = PointKey::voronoi_vertex(from);
    for (std::size_t q = 0; q < crossings.size(); ++q) {
      const Crossing& x = crossings[forward ? q : crossings.size() - 1 - q];
      add(at, x.key, w);
      w += forward ? x.delta : -x.delta;
      at = x.key;
    }
    add(at, PointKey::voronoi_vertex(to), w);
  }
  for (const Segment& s : cut_edges(vc, f, pieces, cell_begin)) add(s[0], s[1], 1);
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
  const Plane plane = vc.face_plane(f);
  const Vec3 n{plane.a, plane.b, plane.c};
  const int axis = dominant_axis(plane);
  std::vector<Vec2> points;
  for (const PointKey& k : keys) points.push_back(project_to_plane_axes(positions.position(k), axis));
  std::vector<std::array<std::uint32_t, 2>> local_segments;
  for (const Segment& s : segments) local_segments.push_back({local(s[0]), local(s[1])});
  CapTriangulation cap = triangulate_cap(points, local_segments);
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
  for (const auto& split : cap.split_segments) {
    FaceCap::Split named{{key_of(split.from), key_of(split.to)}, {}};
    for (std::uint32_t q : split.inner) named.inner.push_back(key_of(q));
    out.cap.splits.push_back(std::move(named));
  }
  // Merged points would need renaming in every cell that uses them: still a defect.
  out.defects = cap.merged.size() + (cap.split_segments.empty() ? cap.extra_points.size() : 0);
  return out;
}

}  // namespace

CellCaps build_cell_caps(const VoronoiComplex& vc, const WorkMesh& mesh, const std::vector<ClipPiece>& pieces,
                         const std::vector<std::size_t>& cell_begin, bool closed, PointPositions& positions,
                         const Parallel& parallel) {
  CellCaps caps;
  std::vector<std::vector<Crossing>> on_edges;
  if (closed) {
    on_edges = crossings_on_edges(vc, mesh, positions);
    caps.winding = vertex_winding(vc, on_edges, caps.winding_conflicts);
  }
  std::vector<FaceResult> results(vc.faces.size());
  std::vector<std::size_t> open_chains(vc.faces.size(), 0);
  parallel.for_blocks(vc.faces.size(), 16, [&](std::size_t begin, std::size_t end) {
    for (std::size_t f = begin; f < end; ++f) {
      const auto face = static_cast<std::uint32_t>(f);
      const auto segments = closed ? cap_loops(vc, face, on_edges, caps.winding, pieces, cell_begin)
                                   : closed_cut_loops(cut_edges(vc, face, pieces, cell_begin), open_chains[f]);
      results[f] = triangulate_face(vc, face, segments, positions);
    }
  });
  caps.faces.resize(vc.faces.size());
  for (std::size_t f = 0; f < results.size(); ++f) {
    for (const auto& [key, p] : results[f].extras) positions.add_cap_extra(key, p);
    caps.defects += results[f].defects;
    caps.open_chains += open_chains[f];
    caps.faces[f] = std::move(results[f].cap);
  }
  return caps;
}

}  // namespace shardkit::fracture::detail
