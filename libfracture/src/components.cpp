#include "components.h"

#include <algorithm>
#include <cmath>

#include "mass_properties.h"
#include "mesh_topology.h"

namespace shardkit::fracture::detail {
namespace {

struct Shell {
  std::vector<std::uint32_t> faces;
  double volume = 0;
  int owner = -1;  // for a void: the index of the enclosing solid shell
};

std::vector<Shell> find_shells(const WorkMesh& mesh) {
  std::vector<std::uint32_t> labels;
  std::uint32_t count = label_components(mesh.triangles, mesh.positions.size(), labels);
  std::vector<Shell> shells(count);
  for (std::uint32_t f = 0; f < labels.size(); ++f) shells[labels[f]].faces.push_back(f);
  for (Shell& s : shells) {
    Vec3 origin = mesh.positions[mesh.triangles[s.faces[0]][0]];
    s.volume = signed_volume(mesh.positions, mesh.triangles, s.faces, origin);
  }
  return shells;
}

// A point strictly inside shell s's first triangle, to test where the shell lies.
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

}  // namespace

std::vector<WorkMesh> split_into_solids(const WorkMesh& mesh, bool closed_input) {
  std::vector<Shell> shells = find_shells(mesh);
  if (closed_input) assign_voids(mesh, shells);
  std::vector<std::vector<std::uint32_t>> groups;
  std::vector<int> group_of(shells.size(), -1);
  for (std::size_t i = 0; i < shells.size(); ++i) {
    if (shells[i].owner >= 0) continue;
    group_of[i] = static_cast<int>(groups.size());
    groups.push_back(shells[i].faces);
  }
  for (std::size_t i = 0; i < shells.size(); ++i) {
    if (shells[i].owner < 0) continue;
    auto& g = groups[group_of[shells[i].owner]];
    g.insert(g.end(), shells[i].faces.begin(), shells[i].faces.end());
  }
  std::vector<WorkMesh> solids;
  solids.reserve(groups.size());
  for (auto& g : groups) {
    std::sort(g.begin(), g.end());  // keep the source's triangle order
    solids.push_back(extract_triangles(mesh, g));
  }
  return solids;
}

std::size_t orient_outward(WorkMesh& mesh) {
  std::vector<Shell> shells = find_shells(mesh);
  assign_voids(mesh, shells);
  std::size_t flipped = 0;
  for (const Shell& s : shells) {
    if (s.volume >= 0 || s.owner >= 0) continue;
    ++flipped;
    for (std::uint32_t f : s.faces) {
      std::swap(mesh.triangles[f][1], mesh.triangles[f][2]);
      if (mesh.has_normals) std::swap(mesh.corner_normals[3 * f + 1], mesh.corner_normals[3 * f + 2]);
      if (mesh.has_uvs) std::swap(mesh.corner_uvs[3 * f + 1], mesh.corner_uvs[3 * f + 2]);
    }
  }
  return flipped;
}

}  // namespace shardkit::fracture::detail
