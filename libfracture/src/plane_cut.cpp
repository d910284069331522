#include "plane_cut.h"

#include <algorithm>
#include <cmath>
#include <tuple>
#include <unordered_map>

#include "cap_loops.h"
#include "cap_triangulation.h"
#include "loop_chains.h"
#include "exact_predicates.h"
#include "shardkit/timer.h"

namespace shardkit::fracture::detail {
namespace {

double evaluate(const Plane& p, const Vec3& v) { return p.a * v.x + p.b * v.y + p.c * v.z + p.d; }

// A point of a split triangle: an original corner, or a new vertex on one of its edges.
struct Corner {
  std::uint32_t vertex;
  int from, to;  // corner indices (0..2) in the source triangle; from == to for an original corner
  double t;      // position from `from` to `to`
};

class Splitter {
 public:
  Splitter(const WorkMesh& mesh, const Plane& plane, std::uint32_t plane_id, const Parallel& parallel)
      : mesh_(mesh), plane_(plane), plane_id_(plane_id) {
    classify_points(plane, mesh.positions, sign_, parallel);
    for (std::size_t v = 0; v < mesh.positions.size(); ++v)
      if (mesh.on_planes[v].has(plane_id)) sign_[v] = 0;
  }

  // Every vertex of a part is used by its triangles, so the signs alone tell.
  bool crosses() const {
    bool pos = false, neg = false;
    for (std::int8_t s : sign_) {
      pos |= s > 0;
      neg |= s < 0;
    }
    return pos && neg;
  }

  void split_all(WorkMesh& positive, WorkMesh& negative) {
    // Copied only now: most parts a plane meets are not crossed by it.
    positions_ = mesh_.positions;
    on_planes_ = mesh_.on_planes;
    for (std::size_t t = 0; t < mesh_.triangles.size(); ++t) split(t, positive, negative);
  }

  std::vector<Vec3>& positions() { return positions_; }
  std::vector<OnPlanes>& on_planes() { return on_planes_; }
  bool on_plane(std::uint32_t v) const { return v >= sign_.size() || sign_[v] == 0; }

 private:
  // The one vertex where edge (u, v) crosses the plane, shared by both its triangles.
  std::uint32_t crossing_vertex(std::uint32_t u, std::uint32_t v, double& t_from_u) {
    std::uint32_t lo = std::min(u, v), hi = std::max(u, v);
    std::uint64_t key = (std::uint64_t(lo) << 32) | hi;
    double dlo = evaluate(plane_, positions_[lo]), dhi = evaluate(plane_, positions_[hi]);
    double t = dlo - dhi != 0 ? dlo / (dlo - dhi) : 0.5;
    t = std::clamp(t, 0.0, 1.0);
    t_from_u = u == lo ? t : 1 - t;
    auto [it, inserted] = edge_vertex_.try_emplace(key, 0);
    if (!inserted) return it->second;
    // Interpolate from the nearer end so the rounding error stays small.
    Vec3 p = t <= 0.5 ? lerp(positions_[lo], positions_[hi], t) : lerp(positions_[hi], positions_[lo], 1 - t);
    OnPlanes on;
    on.add(plane_id_);
    for (std::uint32_t id : on_planes_[lo].ids)
      if (id != kNoPlane && on_planes_[hi].has(id)) on.add(id);
    it->second = static_cast<std::uint32_t>(positions_.size());
    positions_.push_back(p);
    on_planes_.push_back(on);
    return it->second;
  }

  void emit(std::size_t t, const Corner& a, const Corner& b, const Corner& c, WorkMesh& out) {
    out.triangles.push_back({a.vertex, b.vertex, c.vertex});
    out.materials.push_back(mesh_.materials[t]);
    for (const Corner* k : {&a, &b, &c}) {
      if (mesh_.has_normals) {
        const Vec3* n = &mesh_.corner_normals[3 * t];
        out.corner_normals.push_back(k->from == k->to ? n[k->from] : normalized(lerp(n[k->from], n[k->to], k->t)));
      }
      if (mesh_.has_uvs) {
        const Vec2* uv = &mesh_.corner_uvs[3 * t];
        out.corner_uvs.push_back(k->from == k->to ? uv[k->from] : lerp(uv[k->from], uv[k->to], k->t));
      }
    }
  }

  Corner original(const Triangle& tri, int c) const { return {tri[c], c, c, 0.0}; }
  Corner on_edge(const Triangle& tri, int c0, int c1) {
    double t;
    std::uint32_t v = crossing_vertex(tri[c0], tri[c1], t);
    return {v, c0, c1, t};
  }

  // A triangle wholly in the plane belongs to the side its outward normal faces away
  // from: that is where its solid is.
  bool coplanar_goes_positive(const Triangle& tri) const {
    Vec3 n = cross(positions_[tri[1]] - positions_[tri[0]], positions_[tri[2]] - positions_[tri[0]]);
    return n.x * plane_.a + n.y * plane_.b + n.z * plane_.c < 0;
  }

  void split(std::size_t t, WorkMesh& positive, WorkMesh& negative) {
    const Triangle& tri = mesh_.triangles[t];
    int s[3] = {sign_[tri[0]], sign_[tri[1]], sign_[tri[2]]};
    bool has_pos = s[0] > 0 || s[1] > 0 || s[2] > 0;
    bool has_neg = s[0] < 0 || s[1] < 0 || s[2] < 0;
    if (!has_pos || !has_neg) {
      bool to_positive = has_pos || (!has_neg && coplanar_goes_positive(tri));
      copy_triangle(mesh_, t, to_positive ? positive : negative);
      return;
    }
    auto side = [&](int sign) -> WorkMesh& { return sign > 0 ? positive : negative; };
    // One corner on the plane, the other two on opposite sides: two triangles.
    for (int c = 0; c < 3; ++c) {
      if (s[c] != 0) continue;
      int c1 = (c + 1) % 3, c2 = (c + 2) % 3;
      Corner q = on_edge(tri, c1, c2);
      emit(t, original(tri, c), original(tri, c1), q, side(s[c1]));
      emit(t, original(tri, c), q, original(tri, c2), side(s[c2]));
      return;
    }
    // No corner on the plane: one corner alone on its side, a triangle and a quad.
    int lone = s[0] == s[1] ? 2 : (s[0] == s[2] ? 1 : 0);
    int c1 = (lone + 1) % 3, c2 = (lone + 2) % 3;
    Corner a = on_edge(tri, lone, c1), b = on_edge(tri, lone, c2);
    emit(t, original(tri, lone), a, b, side(s[lone]));
    WorkMesh& other = side(s[c1]);
    // Split the quad a, c1, c2, b along its shorter diagonal.
    Vec3 pa = positions_[a.vertex], pb = positions_[b.vertex];
    Vec3 p1 = positions_[tri[c1]], p2 = positions_[tri[c2]];
    if (dot(pa - p2, pa - p2) <= dot(pb - p1, pb - p1)) {
      emit(t, a, original(tri, c1), original(tri, c2), other);
      emit(t, a, original(tri, c2), b, other);
    } else {
      emit(t, a, original(tri, c1), b, other);
      emit(t, b, original(tri, c1), original(tri, c2), other);
    }
  }

  const WorkMesh& mesh_;
  Plane plane_;
  std::uint32_t plane_id_;
  std::vector<std::int8_t> sign_;
  std::vector<Vec3> positions_;
  std::vector<OnPlanes> on_planes_;
  // Looked up only, never iterated, so its order cannot reach the output.
  std::unordered_map<std::uint64_t, std::uint32_t> edge_vertex_;
};

using Edge = std::array<std::uint32_t, 2>;

// The directed edges in the plane that bound `side`'s surface: those whose opposite
// half-edge the side does not have (counted with multiplicity).
std::vector<Edge> open_plane_edges(const WorkMesh& side, const Splitter& splitter) {
  std::vector<std::pair<Edge, int>> counted;
  for (const Triangle& t : side.triangles)
    for (int c = 0; c < 3; ++c) {
      std::uint32_t u = t[c], v = t[(c + 1) % 3];
      if (!splitter.on_plane(u) || !splitter.on_plane(v)) continue;
      counted.push_back(u < v ? std::pair{Edge{u, v}, 1} : std::pair{Edge{v, u}, -1});
    }
  std::sort(counted.begin(), counted.end());
  std::vector<Edge> open;
  for (std::size_t i = 0; i < counted.size();) {
    std::size_t j = i;
    int net = 0;
    for (; j < counted.size() && counted[j].first == counted[i].first; ++j) net += counted[j].second;
    Edge e = counted[i].first;
    for (int k = 0; k < std::abs(net); ++k) open.push_back(net > 0 ? e : Edge{e[1], e[0]});
    i = j;
  }
  return open;
}

// Builds the cap triangles for one side from the loops of its open plane edges.
class CapBuilder {
 public:
  CapBuilder(const Plane& plane, std::uint32_t plane_id, const CapStyle& style, Splitter& splitter)
      : plane_{plane}, plane_id_(plane_id), style_(style), splitter_(splitter) {
    axis_ = dominant_axis(plane);
  }

  // Pairs (vertex, the vertex it must become) for points the triangulation merged.
  const std::vector<Edge>& merges() const { return merges_; }
  // Surface edges the cap passes through more points on: they must be split too.
  const std::vector<CapTriangulation::SplitSegment>& splits() const { return splits_; }

  // loop_edges: the side's open half-edges in the plane; the cap runs each backwards.
  void add_cap(const std::vector<Edge>& loop_edges, WorkMesh& side, std::size_t& defects) {
    if (loop_edges.empty()) return;
    ProjectedLoops loops = project_loops(splitter_.positions(), loop_edges, axis_, /*reverse=*/true);
    std::vector<std::uint32_t>& vertices = loops.vertices;
    CapTriangulation cap = triangulate_cap(loops.points, loops.segments);
    defects += cap.extra_points.size();
    for (const Vec2& q : cap.extra_points) vertices.push_back(lift(q));
    for (const auto& [from, to] : cap.merged) merges_.push_back({vertices[from], vertices[to]});
    for (auto split : cap.split_segments) {
      split.from = vertices[split.from];
      split.to = vertices[split.to];
      for (std::uint32_t& v : split.inner) v = vertices[v];
      splits_.push_back(std::move(split));
    }
    // Cap normals and UVs are filled in once the parts are final (cap_attributes.h);
    // here they only hold the place.
    for (const auto& t : cap.triangles) {
      side.triangles.push_back({vertices[t[0]], vertices[t[1]], vertices[t[2]]});
      side.materials.push_back(style_.material);
      if (side.has_normals) side.corner_normals.insert(side.corner_normals.end(), 3, Vec3{});
      if (side.has_uvs) side.corner_uvs.insert(side.corner_uvs.end(), 3, Vec2{});
    }
  }

 private:
  struct PlaneCoefficients {
    const Plane& p;
    double operator[](int k) const { return k == 0 ? p.a : (k == 1 ? p.b : p.c); }
  };

  // A point CGAL added in 2D, put back on the plane.
  std::uint32_t lift(const Vec2& q) {
    Vec3 p;
    int k1 = (axis_ + 1) % 3, k2 = (axis_ + 2) % 3;
    p[k1] = q.x;
    p[k2] = q.y;
    p[axis_] = -(plane_[k1] * q.x + plane_[k2] * q.y + plane_.p.d) / plane_[axis_];
    OnPlanes on;
    on.add(plane_id_);
    splitter_.positions().push_back(p);
    splitter_.on_planes().push_back(on);
    return static_cast<std::uint32_t>(splitter_.positions().size() - 1);
  }

  PlaneCoefficients plane_;
  std::uint32_t plane_id_;
  CapStyle style_;
  Splitter& splitter_;
  int axis_;
  std::vector<Edge> merges_;
  std::vector<CapTriangulation::SplitSegment> splits_;
};

// Splits triangle t of `side` along its edge from corner c to corner c+1 through
// `inner` (ordered from that edge's start), fanning from the opposite corner.
void fan_split(WorkMesh& side, std::size_t t, int c, const std::vector<std::uint32_t>& inner,
               const std::vector<Vec3>& positions, WorkMesh& out) {
  const Triangle tri = side.triangles[t];
  const int c1 = (c + 1) % 3, c2 = (c + 2) % 3;
  const Vec3 a = positions[tri[c]], b = positions[tri[c1]];
  const double len2 = dot(b - a, b - a);
  auto corner = [&](std::uint32_t v, double u, int from, int to) {
    return std::tuple{v, u, from, to};
  };
  std::vector<std::tuple<std::uint32_t, double, int, int>> chain{corner(tri[c], 0, c, c)};
  for (std::uint32_t v : inner) {
    double u = len2 > 0 ? std::clamp(dot(positions[v] - a, b - a) / len2, 0.0, 1.0) : 0.5;
    chain.push_back(corner(v, u, c, c1));
  }
  chain.push_back(corner(tri[c1], 0, c1, c1));
  for (std::size_t k = 0; k + 1 < chain.size(); ++k) {
    out.triangles.push_back({std::get<0>(chain[k]), std::get<0>(chain[k + 1]), tri[c2]});
    out.materials.push_back(side.materials[t]);
    for (const auto& [v, u, from, to] : {chain[k], chain[k + 1], corner(tri[c2], 0, c2, c2)}) {
      if (side.has_normals) {
        const Vec3* n = &side.corner_normals[3 * t];
        out.corner_normals.push_back(from == to ? n[from] : normalized(lerp(n[from], n[to], u)));
      }
      if (side.has_uvs) {
        const Vec2* uv = &side.corner_uvs[3 * t];
        out.corner_uvs.push_back(from == to ? uv[from] : lerp(uv[from], uv[to], u));
      }
    }
  }
}

// Where the cap passes through more points along a loop segment than the surface
// edge beside it has, the surface triangle is split there too, so no T-junction
// opens a seam. Only self-intersecting inputs (crossing loops) and points exactly on
// a segment need this.
void apply_splits(const std::vector<CapTriangulation::SplitSegment>& splits, const std::vector<Vec3>& positions,
                  WorkMesh& side) {
  if (splits.empty()) return;
  std::vector<std::pair<Edge, std::size_t>> lookup;
  for (std::size_t i = 0; i < splits.size(); ++i)
    lookup.push_back({{std::min(splits[i].from, splits[i].to), std::max(splits[i].from, splits[i].to)}, i});
  std::sort(lookup.begin(), lookup.end());
  auto find = [&](std::uint32_t u, std::uint32_t v) -> const CapTriangulation::SplitSegment* {
    Edge key{std::min(u, v), std::max(u, v)};
    auto it = std::lower_bound(lookup.begin(), lookup.end(), std::pair{key, std::size_t{0}});
    return it != lookup.end() && it->first == key ? &splits[it->second] : nullptr;
  };
  // A triangle with two split edges is split once per pass.
  for (int pass = 0; pass < 3; ++pass) {
    WorkMesh out;
    out.has_normals = side.has_normals;
    out.has_uvs = side.has_uvs;
    bool changed = false;
    for (std::size_t t = 0; t < side.triangles.size(); ++t) {
      const Triangle& tri = side.triangles[t];
      int c = 0;
      const CapTriangulation::SplitSegment* split = nullptr;
      for (; c < 3 && !split; ++c) split = find(tri[c], tri[(c + 1) % 3]);
      if (!split) {
        copy_triangle(side, t, out);
        continue;
      }
      --c;
      std::vector<std::uint32_t> inner = split->inner;
      if (split->from != tri[c]) std::reverse(inner.begin(), inner.end());
      fan_split(side, t, c, inner, positions, out);
      changed = true;
    }
    side.triangles = std::move(out.triangles);
    side.materials = std::move(out.materials);
    side.corner_normals = std::move(out.corner_normals);
    side.corner_uvs = std::move(out.corner_uvs);
    if (!changed) break;
  }
}

// Renames merged vertices and drops the triangles that collapse: the tiny edges
// between merged points disappear as in an edge collapse.
void apply_merges(const std::vector<Edge>& merges, WorkMesh& side) {
  if (merges.empty()) return;
  std::vector<Edge> sorted = merges;
  std::sort(sorted.begin(), sorted.end());
  auto target = [&](std::uint32_t v) {
    auto it = std::lower_bound(sorted.begin(), sorted.end(), Edge{v, 0});
    return it != sorted.end() && (*it)[0] == v ? (*it)[1] : v;
  };
  WorkMesh kept;
  kept.has_normals = side.has_normals;
  kept.has_uvs = side.has_uvs;
  for (std::size_t t = 0; t < side.triangles.size(); ++t) {
    Triangle tri = side.triangles[t];
    for (std::uint32_t& v : tri) v = target(v);
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[2] == tri[0]) continue;
    copy_triangle(side, t, kept);
    kept.triangles.back() = tri;
  }
  side.triangles = std::move(kept.triangles);
  side.materials = std::move(kept.materials);
  side.corner_normals = std::move(kept.corner_normals);
  side.corner_uvs = std::move(kept.corner_uvs);
}

void prepare_side(const WorkMesh& mesh, std::uint32_t plane_index, WorkMesh& side) {
  side.has_normals = mesh.has_normals;
  side.has_uvs = mesh.has_uvs;
  // Room for every triangle on each side: growing by doubling would copy the
  // corner attributes several times over.
  const std::size_t room = mesh.triangles.size() + mesh.triangles.size() / 8 + 16;
  side.triangles.reserve(room);
  side.materials.reserve(room);
  if (side.has_normals) side.corner_normals.reserve(3 * room);
  if (side.has_uvs) side.corner_uvs.reserve(3 * room);
  side.cut_by = mesh.cut_by;
  side.cut_by.push_back(plane_index);
}

bool is_reverse_of(std::vector<Edge> a, std::vector<Edge> b) {
  for (Edge& e : b) std::swap(e[0], e[1]);
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  return a == b;
}

}  // namespace

CutResult cut_by_plane(const WorkMesh& mesh, const Plane& plane, std::uint32_t plane_id,
                       std::uint32_t plane_index, const CapStyle& style, const Parallel& parallel) {
  CutResult result;
  SteadyTime start = now();
  Splitter splitter(mesh, plane, plane_id, parallel);
  if (!splitter.crosses()) {
    result.cut_ms = ms_since(start);
    return result;
  }
  result.crossed = true;
  prepare_side(mesh, plane_index, result.positive);
  prepare_side(mesh, plane_index, result.negative);
  splitter.split_all(result.positive, result.negative);
  result.cut_ms = ms_since(start);

  start = now();
  std::vector<Edge> pos_open = open_plane_edges(result.positive, splitter);
  std::vector<Edge> neg_open = open_plane_edges(result.negative, splitter);
  bool mirrored = is_reverse_of(pos_open, neg_open);
  std::vector<Edge> pos_loops = closed_loops(pos_open, result.open_chains, result.positive_loops);
  std::vector<Edge> neg_loops =
      mirrored ? std::vector<Edge>{} : closed_loops(neg_open, result.open_chains, result.negative_loops);
  if (mirrored) result.negative_loops = result.positive_loops;
  if (mirrored) {
    // The usual case (a closed input): one triangulation serves both caps.
    WorkMesh cap;
    cap.has_normals = result.positive.has_normals;
    cap.has_uvs = result.positive.has_uvs;
    CapBuilder builder(plane, plane_id, style, splitter);
    builder.add_cap(pos_loops, cap, result.cap_defects);
    for (WorkMesh* side : {&result.positive, &result.negative}) {
      apply_merges(builder.merges(), *side);
      apply_splits(builder.splits(), splitter.positions(), *side);
    }
    for (std::size_t t = 0; t < cap.triangles.size(); ++t) copy_triangle(cap, t, result.positive);
    for (std::size_t t = 0; t < cap.triangles.size(); ++t) {
      Triangle tri = cap.triangles[t];
      result.negative.triangles.push_back({tri[0], tri[2], tri[1]});
      result.negative.materials.push_back(style.material);
      if (cap.has_normals) result.negative.corner_normals.insert(result.negative.corner_normals.end(), 3, Vec3{});
      if (cap.has_uvs) result.negative.corner_uvs.insert(result.negative.corner_uvs.end(), 3, Vec2{});
    }
  } else {
    for (auto [loops, side] : {std::pair{&pos_loops, &result.positive}, std::pair{&neg_loops, &result.negative}}) {
      CapBuilder builder(plane, plane_id, style, splitter);
      builder.add_cap(*loops, *side, result.cap_defects);
      apply_merges(builder.merges(), *side);
      apply_splits(builder.splits(), splitter.positions(), *side);
    }
  }
  result.positive.positions = splitter.positions();
  result.positive.on_planes = splitter.on_planes();
  result.negative.positions = std::move(splitter.positions());
  result.negative.on_planes = std::move(splitter.on_planes());
  result.cap_ms = ms_since(start);
  return result;
}

}  // namespace shardkit::fracture::detail
