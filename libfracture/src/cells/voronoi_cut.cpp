#include "voronoi_cut.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include <optional>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include "shardkit/mix64.h"
#include "shardkit/timer.h"

#include "cell_caps.h"
#include "cell_clip.h"
#include "cell_points.h"
#include "voronoi_complex.h"

namespace shardkit::fracture::detail {
namespace {

constexpr std::uint32_t kNone = 0xffffffffu;
using IK = CGAL::Exact_predicates_inexact_constructions_kernel;
IK::Point_3 ik(const Vec3& p) { return {p.x, p.y, p.z}; }

void box_of(const std::vector<Vec3>& a, const std::vector<Vec3>& b, Vec3& lo, Vec3& hi) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  lo = {inf, inf, inf};
  hi = {-inf, -inf, -inf};
  for (const auto* points : {&a, &b})
    for (const Vec3& p : *points)
      for (int k = 0; k < 3; ++k) {
        lo[k] = std::min(lo[k], p[k]);
        hi[k] = std::max(hi[k], p[k]);
      }
}

// Triangles whose three corners are strictly inside one cell lie wholly in it (cells
// are convex); the rest are clipped, each in its own slot so the result does not
// depend on the thread count.
struct Clipped {
  std::vector<std::uint32_t> whole;  // per triangle: its cell, or kNone
  std::vector<ClipPiece> pieces;     // sorted by (cell, triangle)
  std::vector<std::size_t> cell_begin;
};

Clipped clip_triangles(const VoronoiComplex& vc, const WorkMesh& mesh, const NearestSeeds& nearest, const Parallel& parallel) {
  Clipped out;
  const std::size_t n = mesh.triangles.size();
  out.whole.assign(n, kNone);
  std::vector<std::uint32_t> crossing;
  for (std::uint32_t t = 0; t < n; ++t) {
    const Triangle& tri = mesh.triangles[t];
    const std::uint32_t c = nearest.seed[tri[0]];
    const bool one_cell = nearest.seed[tri[1]] == c && nearest.seed[tri[2]] == c && !nearest.tie[tri[0]] &&
                          !nearest.tie[tri[1]] && !nearest.tie[tri[2]];
    if (one_cell) out.whole[t] = c;
    else crossing.push_back(t);
  }
  std::vector<std::vector<ClipPiece>> slots(crossing.size());
  parallel.for_blocks(crossing.size(), 256, [&](std::size_t begin, std::size_t end) {
    TriangleClipper clipper(vc, mesh);
    for (std::size_t q = begin; q < end; ++q) {
      const Triangle& tri = mesh.triangles[crossing[q]];
      clipper.clip(crossing[q], {nearest.seed[tri[0]], nearest.seed[tri[1]], nearest.seed[tri[2]]}, slots[q]);
    }
  });
  for (auto& slot : slots)
    for (ClipPiece& p : slot) out.pieces.push_back(std::move(p));
  std::stable_sort(out.pieces.begin(), out.pieces.end(),
                   [](const ClipPiece& a, const ClipPiece& b) { return std::pair{a.cell, a.triangle} < std::pair{b.cell, b.triangle}; });
  out.cell_begin.assign(vc.real_seeds + 1, 0);
  for (const ClipPiece& p : out.pieces) ++out.cell_begin[p.cell + 1];
  for (std::size_t i = 0; i < vc.real_seeds; ++i) out.cell_begin[i + 1] += out.cell_begin[i];
  return out;
}

std::vector<PointKey> triangle_point_keys(const std::vector<ClipPiece>& pieces) {
  std::vector<PointKey> keys;
  for (const ClipPiece& p : pieces)
    for (const PointKey& k : p.points)
      if (k.kind() == PointKind::triangle_point) keys.push_back(k);
  return keys;
}

// Barycentric coordinates of p in triangle abc (p in its plane, up to rounding).
std::array<double, 3> barycentric(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& p) {
  const Vec3 n = cross(b - a, c - a);
  const double nn = dot(n, n);
  if (!(nn > 0)) return {1.0 / 3, 1.0 / 3, 1.0 / 3};
  const double u = dot(cross(c - b, p - b), n) / nn, v = dot(cross(a - c, p - c), n) / nn;
  return {u, v, 1 - u - v};
}

// Builds one cell's mesh from its whole triangles, clipped pieces and caps.
class CellBuilder {
 public:
  CellBuilder(const WorkMesh& mesh, const PointPositions& positions) : mesh_(mesh), positions_(positions) {
    out_.has_normals = mesh.has_normals;
    out_.has_uvs = mesh.has_uvs;
  }

  void add_whole(std::uint32_t t) {
    const Triangle& tri = mesh_.triangles[t];
    add_surface(t, {PointKey::original(tri[0]), PointKey::original(tri[1]), PointKey::original(tri[2])});
  }

  // splits: the cell's cap splits by unordered segment ends (see FaceCap::Split).
  void add_piece(const ClipPiece& piece, const std::map<std::pair<PointKey, PointKey>, const FaceCap::Split*>& splits) {
    const std::vector<PointKey>* points = &piece.points;
    std::vector<PointKey> split_points;
    if (!splits.empty()) {
      const std::size_t n = piece.points.size();
      for (std::size_t q = 0; q < n; ++q) {
        const PointKey &u = piece.points[q], &v = piece.points[(q + 1) % n];
        split_points.push_back(u);
        if (piece.support[q] < 0) continue;
        auto it = splits.find(u < v ? std::pair{u, v} : std::pair{v, u});
        if (it == splits.end()) continue;
        const FaceCap::Split& s = *it->second;
        if (s.segment[0] == u) split_points.insert(split_points.end(), s.inner.begin(), s.inner.end());
        else split_points.insert(split_points.end(), s.inner.rbegin(), s.inner.rend());
      }
      points = &split_points;
    }
    for (std::size_t q = 1; q + 1 < points->size(); ++q) add_surface(piece.triangle, {(*points)[0], (*points)[q], (*points)[q + 1]});
  }

  void add_cap(const std::array<PointKey, 3>& keys, std::uint32_t material) {
    corners_.insert(corners_.end(), keys.begin(), keys.end());
    out_.materials.push_back(material);
    if (out_.has_normals) out_.corner_normals.insert(out_.corner_normals.end(), 3, Vec3{});
    if (out_.has_uvs) out_.corner_uvs.insert(out_.corner_uvs.end(), 3, Vec2{});
  }

  bool empty() const { return corners_.empty(); }

  // Numbers the points; points at the same position become one vertex.
  WorkMesh finish() {
    // Each corner's point, numbered in order of first use: mesh vertices through a
    // per-thread table (most corners are), constructed points by sorting their keys.
    std::vector<std::uint32_t> point_of(corners_.size());
    std::vector<PointKey> points;
    thread_local std::vector<std::uint32_t> original_point;
    thread_local std::vector<std::uint64_t> original_stamp;
    thread_local std::uint64_t stamp = 0;
    if (original_point.size() < mesh_.positions.size()) {
      original_point.resize(mesh_.positions.size());
      original_stamp.assign(mesh_.positions.size(), 0);
    }
    ++stamp;
    std::vector<std::uint32_t> constructed;
    for (std::uint32_t c = 0; c < corners_.size(); ++c) {
      const PointKey& k = corners_[c];
      if (k.kind() != PointKind::original) {
        constructed.push_back(c);
        continue;
      }
      const std::uint32_t v = k.v[1];
      if (original_stamp[v] != stamp) {
        original_stamp[v] = stamp;
        original_point[v] = static_cast<std::uint32_t>(points.size());
        points.push_back(k);
      }
      point_of[c] = original_point[v];
    }
    std::stable_sort(constructed.begin(), constructed.end(),
                     [&](std::uint32_t a, std::uint32_t b) { return corners_[a] < corners_[b]; });
    for (std::size_t q = 0; q < constructed.size(); ++q) {
      const std::uint32_t c = constructed[q];
      if (q == 0 || corners_[c] != corners_[constructed[q - 1]]) points.push_back(corners_[c]);
      point_of[c] = static_cast<std::uint32_t>(points.size() - 1);
    }
    // Points at the same position become one vertex (distinct names can round alike).
    std::vector<Vec3> at(points.size());
    for (std::size_t k = 0; k < points.size(); ++k) at[k] = positions_.position(points[k]);
    std::vector<std::uint32_t> by_position(points.size());
    for (std::uint32_t k = 0; k < points.size(); ++k) by_position[k] = k;
    auto less = [&](std::uint32_t a, std::uint32_t b) {
      return std::tie(at[a].x, at[a].y, at[a].z, a) < std::tie(at[b].x, at[b].y, at[b].z, b);
    };
    std::sort(by_position.begin(), by_position.end(), less);
    std::vector<std::uint32_t> same(points.size());
    for (std::size_t q = 0; q < by_position.size(); ++q) {
      const std::uint32_t k = by_position[q];
      same[k] = q > 0 && at[k] == at[by_position[q - 1]] ? same[by_position[q - 1]] : k;
    }
    std::vector<std::uint32_t> vertex(points.size(), 0xffffffffu);
    for (std::uint32_t k = 0; k < points.size(); ++k) {
      if (vertex[same[k]] == 0xffffffffu) {
        vertex[same[k]] = static_cast<std::uint32_t>(out_.positions.size());
        out_.positions.push_back(at[same[k]]);
      }
      vertex[k] = vertex[same[k]];
    }
    out_.on_planes.assign(out_.positions.size(), OnPlanes{});
    WorkMesh kept;
    kept.has_normals = out_.has_normals;
    kept.has_uvs = out_.has_uvs;
    for (std::size_t t = 0; t < out_.materials.size(); ++t) {
      Triangle tri;
      for (int c = 0; c < 3; ++c) tri[c] = vertex[point_of[3 * t + c]];
      if (tri[0] == tri[1] || tri[1] == tri[2] || tri[2] == tri[0]) continue;  // collapsed by the merge
      kept.triangles.push_back(tri);
      kept.materials.push_back(out_.materials[t]);
      if (kept.has_normals)
        kept.corner_normals.insert(kept.corner_normals.end(), out_.corner_normals.begin() + 3 * t,
                                   out_.corner_normals.begin() + 3 * t + 3);
      if (kept.has_uvs)
        kept.corner_uvs.insert(kept.corner_uvs.end(), out_.corner_uvs.begin() + 3 * t, out_.corner_uvs.begin() + 3 * t + 3);
    }
    kept.positions = std::move(out_.positions);
    kept.on_planes = std::move(out_.on_planes);
    return kept;
  }

 private:
  void add_surface(std::uint32_t t, const std::array<PointKey, 3>& keys) {
    corners_.insert(corners_.end(), keys.begin(), keys.end());
    out_.materials.push_back(mesh_.materials[t]);
    if (!out_.has_normals && !out_.has_uvs) return;
    const Triangle& tri = mesh_.triangles[t];
    for (const PointKey& k : keys) {
      std::array<double, 3> w{0, 0, 0};
      int corner = -1;
      if (k.kind() == PointKind::original)
        for (int c = 0; c < 3; ++c)
          if (tri[c] == k.v[1]) corner = c;
      if (corner >= 0) w[corner] = 1;
      else w = barycentric(mesh_.positions[tri[0]], mesh_.positions[tri[1]], mesh_.positions[tri[2]], positions_.position(k));
      if (out_.has_normals) {
        const Vec3* n = &mesh_.corner_normals[3 * t];
        out_.corner_normals.push_back(corner >= 0 ? n[corner] : normalized(n[0] * w[0] + n[1] * w[1] + n[2] * w[2]));
      }
      if (out_.has_uvs) {
        const Vec2* uv = &mesh_.corner_uvs[3 * t];
        out_.corner_uvs.push_back(uv[0] * w[0] + uv[1] * w[1] + uv[2] * w[2]);
      }
    }
  }

  const WorkMesh& mesh_;
  const PointPositions& positions_;
  std::vector<PointKey> corners_;  // 3 per triangle
  WorkMesh out_;
};

}  // namespace

namespace {

// The solid's winding number at seed i: the number at a vertex v of its cell, stepped
// by each of the cell's triangles that the segment from v to the seed crosses (+1
// entering against the triangle's normal, -1 leaving). The segment lies in the convex
// cell, so only the cell's triangles can cross it. Crossings are exact predicates on
// the doubles (the vertex is its rounded position); a segment that grazes an edge or a
// corner is dropped for the cell's next vertex.
std::optional<int> seed_winding(const VoronoiComplex& vc, const WorkMesh& mesh, std::uint32_t i,
                                const std::vector<std::uint32_t>& triangles, const std::vector<int>& winding) {
  const IK::Point_3 seed(vc.seeds[i].x, vc.seeds[i].y, vc.seeds[i].z);
  for (std::uint32_t f : vc.cell_faces[i])
    for (std::uint32_t v : vc.faces[f].vertices) {
      const Vec3 at = vc.vertex_positions[v];
      const IK::Point_3 from(at.x, at.y, at.z);
      int number = winding[v];
      bool clean = true;
      for (std::uint32_t t : triangles) {
        const Triangle& tri = mesh.triangles[t];
        const IK::Point_3 a = ik(mesh.positions[tri[0]]), b = ik(mesh.positions[tri[1]]), c = ik(mesh.positions[tri[2]]);
        const CGAL::Orientation sf = CGAL::orientation(a, b, c, from), ss = CGAL::orientation(a, b, c, seed);
        if (sf == ss && sf != CGAL::COPLANAR) continue;  // both on one side
        if (sf == CGAL::COPLANAR || ss == CGAL::COPLANAR) {
          clean = false;
          break;
        }
        // Which side of the segment's line each edge passes: all alike, it crosses the
        // triangle; two unlike, it misses; an edge on the line grazes.
        const CGAL::Orientation e[3] = {CGAL::orientation(from, seed, a, b), CGAL::orientation(from, seed, b, c),
                                        CGAL::orientation(from, seed, c, a)};
        int positive = 0, negative = 0;
        for (CGAL::Orientation o : e) positive += o == CGAL::POSITIVE, negative += o == CGAL::NEGATIVE;
        if (positive > 0 && negative > 0) continue;
        if (positive + negative < 3) {
          clean = false;
          break;
        }
        number += sf == CGAL::POSITIVE ? 1 : -1;
      }
      if (clean) return number;
    }
  return std::nullopt;
}

// The seeds the cells are built from: each moved by 2^-40 of the box's diagonal in a
// fixed direction of its own (SplitMix64 of its index). Seeds on a lattice (a points
// file, a grid of centres) put mesh edges exactly through Voronoi edges and make
// Voronoi vertices of four or more seeds; the exact predicates would take those ties
// as they are, but a point reached by two definitions would then get two names. The
// move is thousands of ulps, so no tie survives it, and a trillionth of the model, so
// nothing a user can see moves (a simulation of simplicity in numbers; Edelsbrunner &
// Muecke 1990 do it symbolically).
std::vector<Vec3> untied(const std::vector<Vec3>& seeds, const Vec3& lo, const Vec3& hi) {
  const double step = std::ldexp(std::max(length(hi - lo), 1e-300), -40);
  std::vector<Vec3> moved;
  for (std::size_t i = 0; i < seeds.size(); ++i) {
    const std::uint64_t h = mix64(mix64(0x5eed5ULL) ^ i);
    const Vec3 d{unit_interval_of(mix64(h ^ 1)) - 0.5, unit_interval_of(mix64(h ^ 2)) - 0.5,
                 unit_interval_of(mix64(h ^ 3)) - 0.5};
    moved.push_back(seeds[i] + d * (2 * step));
  }
  return moved;
}

void add_time(std::vector<std::pair<std::string, double>>& timings, const std::string& phase, double ms) {
  for (auto& [name, total] : timings)
    if (name == phase) {
      total += ms;
      return;
    }
  timings.push_back({phase, ms});
}

// One solid through the cells: its piece in every cell it reaches.
void cut_solid(const VoronoiComplex& vc, const WorkMesh& mesh, const NearestSeeds& nearest, bool capped,
               std::uint32_t cap_base, const Parallel& parallel, CellMeshes& out) {
  SteadyTime start = now();
  Clipped clipped = clip_triangles(vc, mesh, nearest, parallel);
  PointPositions positions(vc, mesh, triangle_point_keys(clipped.pieces), parallel);
  add_time(out.timings_ms, "cut", ms_since(start));

  start = now();
  CellCaps caps = build_cell_caps(vc, mesh, clipped.pieces, clipped.cell_begin, capped, positions, parallel);
  out.open_chains += caps.open_chains;
  out.winding_conflicts += caps.winding_conflicts;
  out.cap_defects += caps.defects;
  add_time(out.timings_ms, "cap", ms_since(start));

  start = now();
  std::vector<std::vector<std::uint32_t>> whole(vc.real_seeds);
  for (std::uint32_t t = 0; t < clipped.whole.size(); ++t)
    if (clipped.whole[t] != kNone) whole[clipped.whole[t]].push_back(t);
  if (capped) {
    parallel.for_each(vc.real_seeds, [&](std::size_t i) {
      if (out.seed_inside[i]) return;
      std::vector<std::uint32_t> triangles = whole[i];
      for (std::size_t p = clipped.cell_begin[i]; p < clipped.cell_begin[i + 1]; ++p) triangles.push_back(clipped.pieces[p].triangle);
      const std::optional<int> number = seed_winding(vc, mesh, static_cast<std::uint32_t>(i), triangles, caps.winding);
      if (number && *number != 0) out.seed_inside[i] = 1;
    });
  }
  std::vector<WorkMesh> cells(vc.real_seeds);
  std::vector<std::vector<Plane>> planes(vc.real_seeds);
  std::vector<std::vector<std::uint32_t>> faces(vc.real_seeds);
  parallel.for_each(vc.real_seeds, [&](std::size_t i) {
    CellBuilder builder(mesh, positions);
    for (std::uint32_t t : whole[i]) builder.add_whole(t);
    std::map<std::pair<PointKey, PointKey>, const FaceCap::Split*> splits;
    for (std::uint32_t f : vc.cell_faces[i])
      for (const FaceCap::Split& s : caps.faces[f].splits) {
        const PointKey &a = s.segment[0], &b = s.segment[1];
        splits[a < b ? std::pair{a, b} : std::pair{b, a}] = &s;
      }
    for (std::size_t p = clipped.cell_begin[i]; p < clipped.cell_begin[i + 1]; ++p) builder.add_piece(clipped.pieces[p], splits);
    for (std::uint32_t f : vc.cell_faces[i]) {
      const FaceCap& cap = caps.faces[f];
      if (cap.triangles.empty()) continue;
      const auto& face = vc.faces[f];
      const bool first = face.i == i;
      // One plane per face for both cells, so a point gets the same cap UV on both
      // sides (cap normals follow each triangle's winding).
      const std::uint32_t material = cap_base + static_cast<std::uint32_t>(planes[i].size());
      planes[i].push_back(vc.face_plane(f));
      faces[i].push_back(f);
      for (const auto& t : cap.triangles) builder.add_cap(first ? t : std::array{t[0], t[2], t[1]}, material);
    }
    if (!builder.empty()) cells[i] = builder.finish();
  });
  for (std::uint32_t i = 0; i < vc.real_seeds; ++i) {
    if (cells[i].triangles.empty()) continue;
    out.cells.push_back(std::move(cells[i]));
    out.cell_seeds.push_back(i);
    out.cap_planes.push_back(std::move(planes[i]));
    out.cap_faces.push_back(std::move(faces[i]));
  }
  add_time(out.timings_ms, "assemble", ms_since(start));
}

}  // namespace

CellMeshes cut_into_cells(const std::vector<WorkMesh>& solids, const std::vector<Vec3>& seeds, std::uint32_t cap_base,
                          const Parallel& parallel, const std::function<void(std::size_t, std::size_t)>& progress) {
  CellMeshes out;
  SteadyTime start = now();
  std::vector<Vec3> all;
  for (const WorkMesh& m : solids) all.insert(all.end(), m.positions.begin(), m.positions.end());
  Vec3 lo, hi;
  box_of(all, seeds, lo, hi);
  NearestSeeds nearest;
  const VoronoiComplex vc = build_voronoi(untied(seeds, lo, hi), lo, hi, all, nearest, parallel);
  for (std::uint32_t f = 0; f < vc.faces.size(); ++f) {
    out.face_seeds.push_back({vc.faces[f].i, vc.faces[f].j});
    out.face_planes.push_back(vc.face_plane(f));
  }
  out.seed_inside.assign(vc.real_seeds, 0);
  out.timings_ms.push_back({"voronoi", ms_since(start)});
  std::size_t offset = 0, done = 1;
  if (progress) progress(done, solids.size() + 1);  // the diagram and the nearest seeds
  for (const WorkMesh& m : solids) {
    NearestSeeds mine;
    mine.seed.assign(nearest.seed.begin() + offset, nearest.seed.begin() + offset + m.positions.size());
    mine.tie.assign(nearest.tie.begin() + offset, nearest.tie.begin() + offset + m.positions.size());
    offset += m.positions.size();
    cut_solid(vc, m, mine, m.closed, cap_base, parallel, out);
    if (progress) progress(++done, solids.size() + 1);
  }
  return out;
}

}  // namespace shardkit::fracture::detail
