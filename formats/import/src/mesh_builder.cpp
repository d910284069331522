#include "mesh_builder.h"

namespace shardkit::io::detail {

Vec3 face_normal(Vec3 a, Vec3 b, Vec3 c) { return normalized(cross(b - a, c - a)); }

void MeshBuilder::reserve(std::size_t positions, std::size_t triangles) {
  mesh_.positions.reserve(positions);
  mesh_.triangles.reserve(triangles);
  mesh_.triangle_material.reserve(triangles);
}

void MeshBuilder::add_triangle(const Tri& tri, std::uint32_t material,
                               const CornerNormals* normals, const CornerUvs* uvs) {
  std::size_t before = mesh_.triangles.size();
  mesh_.triangles.push_back(tri);
  mesh_.triangle_material.push_back(material);

  // Corner arrays start only when the first triangle brings data, so files without
  // normals or UVs never pay for them.
  if (normals && !any_normals_) {
    any_normals_ = true;
    mesh_.corner_normals.resize(3 * before);
    normal_given_.resize(before, 0);
  }
  if (any_normals_) {
    for (int k = 0; k < 3; ++k) mesh_.corner_normals.push_back(normals ? (*normals)[k] : Vec3{});
    normal_given_.push_back(normals ? 1 : 0);
  }
  if (uvs && !any_uvs_) {
    any_uvs_ = true;
    mesh_.corner_uvs.resize(3 * before);
  }
  if (any_uvs_) {
    for (int k = 0; k < 3; ++k) mesh_.corner_uvs.push_back(uvs ? (*uvs)[k] : Vec2{});
  }
}

Mesh MeshBuilder::finish() {
  for (std::size_t t = 0; t < normal_given_.size(); ++t) {
    if (normal_given_[t]) continue;
    const Tri& tri = mesh_.triangles[t];
    Vec3 n = face_normal(mesh_.positions[tri[0]], mesh_.positions[tri[1]],
                         mesh_.positions[tri[2]]);
    for (int k = 0; k < 3; ++k) mesh_.corner_normals[3 * t + k] = n;
  }
  normal_given_.clear();
  return std::move(mesh_);
}

Material default_material() {
  Material m;
  m.name = "default";
  return m;  // white, metallic 0, roughness 1: Material's own defaults
}

std::uint32_t add_default_material(Model& model) {
  model.materials.push_back(default_material());
  return static_cast<std::uint32_t>(model.materials.size() - 1);
}

}  // namespace shardkit::io::detail
