#include "components.h"

#include <algorithm>
#include <cmath>

#include "mass_properties.h"

namespace shardkit::fracture::detail {
namespace {

struct Shell {
  std::vector<std::uint32_t> faces;
  double volume = 0;
  bool closed = false;
  int owner = -1;  // for a void: the index of the enclosing solid shell
};

// Volumes are needed to tell voids and inside-out shells; a lone shell that may not
// be flipped needs none.
std::vector<Shell> find_shells(const WorkMesh& mesh, const Topology& topo, bool need_volumes, const Parallel& parallel) {
  std::vector<Shell> shells(topo.count);
  std::vector<std::uint32_t> sizes(topo.count, 0);
  for (std::uint32_t label : topo.labels) ++sizes[label];
  for (std::uint32_t i = 0; i < topo.count; ++i) shells[i].faces.reserve(sizes[i]);
  for (std::uint32_t f = 0; f < topo.labels.size(); ++f) shells[topo.labels[f]].faces.push_back(f);
  for (std::uint32_t i = 0; i < topo.count; ++i) {
    Shell& s = shells[i];
    s.closed = topo.component_edges[i].closed();
    if (!need_volumes) continue;
    Vec3 origin = mesh.positions[mesh.triangles[s.faces[0]][0]];
    s.volume = signed_volume(mesh.positions, mesh.triangles, s.faces, origin, parallel);
  }
  return shells;
}

// A point inside shell s's first triangle, to test where the shell lies.
Vec3 probe_point(const WorkMesh& mesh, const Shell& s) {
  const Triangle& t = mesh.triangles[s.faces[0]];
  return (mesh.positions[t[0]] + mesh.positions[t[1]] + mesh.positions[t[2]]) / 3.0;
}

// For each negative shell, the smallest positive shell whose winding number at the
// void's probe point is about 1 (closed shells give 0 or 1 up to rounding).
void assign_voids(const WorkMesh& mesh, std::vector<Shell>& shells) {
  for (Shell& v : shells) {
    if (v.volume >= 0) continue;
    Vec3 q = probe_point(mesh, v);
    double best = 0;
    for (std::size_t i = 0; i < shells.size(); ++i) {
      const Shell& s = shells[i];
      if (s.volume <= 0 || (v.owner >= 0 && s.volume >= best)) continue;
      if (winding_number(mesh.positions, mesh.triangles, s.faces, q) > 0.5) {
        v.owner = static_cast<int>(i);
        best = s.volume;
      }
    }
  }
}

void flip(WorkMesh& mesh, Shell& s) {
  for (std::uint32_t f : s.faces) {
    std::swap(mesh.triangles[f][1], mesh.triangles[f][2]);
    if (mesh.has_normals) std::swap(mesh.corner_normals[3 * f + 1], mesh.corner_normals[3 * f + 2]);
    if (mesh.has_uvs) std::swap(mesh.corner_uvs[3 * f + 1], mesh.corner_uvs[3 * f + 2]);
  }
  s.volume = -s.volume;
}

// True when the vertices are already numbered in order of first use with none unused,
// so compacting would copy the mesh unchanged.
bool is_compact(const WorkMesh& mesh) {
  std::uint32_t next = 0;
  for (const Triangle& t : mesh.triangles)
    for (std::uint32_t v : t) {
      if (v > next) return false;
      if (v == next) ++next;
    }
  return next == mesh.positions.size();
}

}  // namespace

Solids split_into_solids(WorkMesh mesh, bool flip_inside_out, const Parallel& parallel, Topology* known) {
  Solids out;
  Topology topo = known ? std::move(*known) : analyze_topology(mesh.triangles, mesh.positions.size(), parallel);
  out.edges = topo.total;
  std::vector<Shell> shells = find_shells(mesh, topo, topo.count > 1 || flip_inside_out, parallel);
  const bool closed = topo.total.closed();
  if (closed) {
    assign_voids(mesh, shells);
    if (flip_inside_out)
      for (Shell& s : shells)
        if (s.volume < 0 && s.owner < 0) {
          flip(mesh, s);
          ++out.flipped;
        }
  }
  for (const Shell& s : shells) out.volume += s.volume;

  std::vector<std::vector<std::uint32_t>> groups;
  std::vector<bool> group_closed;
  std::vector<int> group_of(shells.size(), -1);
  for (std::size_t i = 0; i < shells.size(); ++i) {
    if (shells[i].owner >= 0) continue;
    group_of[i] = static_cast<int>(groups.size());
    groups.push_back(shells[i].faces);
    group_closed.push_back(shells[i].closed);
  }
  for (std::size_t i = 0; i < shells.size(); ++i) {
    if (shells[i].owner < 0) continue;
    int g = group_of[shells[i].owner];
    groups[g].insert(groups[g].end(), shells[i].faces.begin(), shells[i].faces.end());
    group_closed[g] = group_closed[g] && shells[i].closed;
  }
  out.meshes.reserve(groups.size());
  if (groups.size() == 1 && groups[0].size() == mesh.triangles.size()) {
    // One solid made of every triangle: only unused vertices need dropping.
    out.whole = out.flipped == 0 && is_compact(mesh);
    out.meshes.push_back(out.whole ? std::move(mesh) : extract_triangles(mesh, {}));
    out.meshes.back().closed = group_closed[0];
    return out;
  }
  for (std::size_t g = 0; g < groups.size(); ++g) {
    std::sort(groups[g].begin(), groups[g].end());  // keep the source's triangle order
    out.meshes.push_back(extract_triangles(mesh, groups[g]));
    out.meshes.back().closed = group_closed[g];
  }
  return out;
}

}  // namespace shardkit::fracture::detail
