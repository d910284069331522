#include "cap_simplify.h"

#include <algorithm>
#include <cmath>

#include "cap_loops.h"
#include "cap_triangulation.h"

namespace shardkit::fracture::detail {
namespace {

constexpr std::uint32_t kSurface = 0xfffffffeu;  // "used by a surface triangle"

// The planes of the caps that use each vertex (at most two are tracked; a third,
// or any surface triangle, makes the vertex a keeper).
struct VertexUse {
  std::uint32_t first = kNoPlane, second = kNoPlane;
  bool keep = false;
  void add(std::uint32_t plane) {
    if (keep || plane == first || plane == second) return;
    if (first == kNoPlane) first = plane;
    else if (second == kNoPlane) second = plane;
    else keep = true;
  }
  bool removable() const { return !keep && second != kNoPlane; }
};

std::vector<bool> removable_vertices(const WorkMesh& mesh, std::uint32_t cap_base, bool& any) {
  std::vector<VertexUse> use(mesh.positions.size());
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const std::uint32_t m = mesh.materials[t];
    for (std::uint32_t v : mesh.triangles[t]) {
      if (m < cap_base) use[v].keep = true;
      else use[v].add(m - cap_base);
    }
  }
  std::vector<bool> removable(use.size());
  any = false;
  for (std::size_t v = 0; v < use.size(); ++v) {
    removable[v] = use[v].removable();
    any = any || removable[v];
  }
  return removable;
}

using Edge = std::array<std::uint32_t, 2>;

// The directed boundary edges of the given cap triangles, with runs through removable
// vertices shortened to one edge. Empty when the boundary is not a set of simple
// chains through those vertices (then the cap is left alone).
std::vector<Edge> shortened_boundary(const WorkMesh& mesh, const std::vector<std::uint32_t>& faces,
                                     const std::vector<bool>& removable, bool& changed) {
  std::vector<Edge> directed;
  for (std::uint32_t f : faces)
    for (int c = 0; c < 3; ++c) directed.push_back({mesh.triangles[f][c], mesh.triangles[f][(c + 1) % 3]});
  std::sort(directed.begin(), directed.end());
  std::vector<Edge> boundary;
  for (const Edge& e : directed)
    if (!std::binary_search(directed.begin(), directed.end(), Edge{e[1], e[0]})) boundary.push_back(e);
  // boundary is sorted by start vertex: the next edge out of a vertex is a lookup.
  auto next = [&](std::uint32_t from) -> const Edge* {
    auto it = std::lower_bound(boundary.begin(), boundary.end(), Edge{from, 0});
    if (it == boundary.end() || (*it)[0] != from) return nullptr;
    if (it + 1 != boundary.end() && (*(it + 1))[0] == from) return nullptr;  // two ways on: not simple
    return &*it;
  };
  std::vector<Edge> shortened;
  changed = false;
  for (const Edge& e : boundary) {
    if (removable[e[0]]) continue;  // covered by the run that starts before it
    std::uint32_t end = e[1];
    for (std::size_t guard = 0; removable[end]; ++guard) {
      const Edge* step = next(end);
      if (!step || guard > boundary.size()) return {};
      end = (*step)[1];
      changed = true;
    }
    shortened.push_back({e[0], end});
  }
  return shortened;
}

// Triangulates one plane's cap again from its shortened boundary. False (and no
// change) when the new triangulation would need points the mesh does not have.
bool retriangulate(const WorkMesh& mesh, const std::vector<Edge>& boundary,
                   const Plane& plane, std::vector<Triangle>& out) {
  ProjectedLoops loops = project_loops(mesh.positions, boundary, dominant_axis(plane), /*reverse=*/false);
  const std::vector<std::uint32_t>& vertices = loops.vertices;
  CapTriangulation cap = triangulate_cap(loops.points, loops.segments);
  if (!cap.extra_points.empty() || !cap.merged.empty() || !cap.split_segments.empty() || cap.triangles.empty())
    return false;
  out.clear();
  for (const auto& t : cap.triangles) out.push_back({vertices[t[0]], vertices[t[1]], vertices[t[2]]});
  return true;
}

}  // namespace

std::size_t simplify_caps(WorkMesh& mesh, std::uint32_t cap_base, const std::vector<Plane>& planes) {
  bool any = false;
  std::vector<bool> removable = removable_vertices(mesh, cap_base, any);
  if (!any) return 0;
  // Cap triangles grouped by plane.
  std::vector<std::pair<std::uint32_t, std::uint32_t>> caps;  // (plane, triangle)
  for (std::uint32_t t = 0; t < mesh.triangles.size(); ++t)
    if (mesh.materials[t] >= cap_base) caps.push_back({mesh.materials[t] - cap_base, t});
  std::sort(caps.begin(), caps.end());

  // First decide every cap's new triangles; apply only if every touched cap succeeds,
  // so a seam is never shortened on one side only.
  std::vector<std::pair<std::uint32_t, std::vector<Triangle>>> replacements;
  std::vector<bool> drop(mesh.triangles.size(), false);
  for (std::size_t i = 0; i < caps.size();) {
    std::size_t j = i;
    std::vector<std::uint32_t> faces;
    for (; j < caps.size() && caps[j].first == caps[i].first; ++j) faces.push_back(caps[j].second);
    const std::uint32_t plane = caps[i].first;
    i = j;
    bool changed = false;
    std::vector<Edge> boundary = shortened_boundary(mesh, faces, removable, changed);
    if (!changed) continue;
    std::vector<Triangle> fresh;
    if (boundary.empty() || !retriangulate(mesh, boundary, planes[plane], fresh)) return 0;
    for (std::uint32_t f : faces) drop[f] = true;
    replacements.push_back({plane, std::move(fresh)});
  }

  WorkMesh out;
  out.has_normals = mesh.has_normals;
  out.has_uvs = mesh.has_uvs;
  out.cut_by = mesh.cut_by;
  out.closed = mesh.closed;
  out.positions = std::move(mesh.positions);
  out.on_planes = std::move(mesh.on_planes);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    if (!drop[t]) copy_triangle(mesh, t, out);
  for (const auto& [plane, triangles] : replacements)
    for (const Triangle& tri : triangles) {
      out.triangles.push_back(tri);
      out.materials.push_back(cap_base + plane);
      // Cap attributes are filled in on the final parts (cap_attributes.h).
      if (out.has_normals) out.corner_normals.insert(out.corner_normals.end(), 3, Vec3{});
      if (out.has_uvs) out.corner_uvs.insert(out.corner_uvs.end(), 3, Vec2{});
    }
  std::size_t removed = 0;
  for (bool r : removable) removed += r;
  const bool closed = out.closed;
  mesh = extract_triangles(out, {});  // drops the removed vertices
  mesh.closed = closed;
  return removed;
}

}  // namespace shardkit::fracture::detail
