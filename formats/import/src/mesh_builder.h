// Collects triangles with optional per-corner normals and UVs, and settles the
// Mesh invariants at the end: corner arrays are empty or 3 per triangle, corners a
// file gave no normal get the face's geometric normal, corners with no UV get (0,0).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "shardkit/model.h"

namespace shardkit::io::detail {

using Tri = std::array<std::uint32_t, 3>;
using CornerNormals = std::array<Vec3, 3>;
using CornerUvs = std::array<Vec2, 3>;

class MeshBuilder {
 public:
  std::uint32_t add_position(Vec3 p) {
    mesh_.positions.push_back(p);
    return static_cast<std::uint32_t>(mesh_.positions.size() - 1);
  }
  std::size_t position_count() const { return mesh_.positions.size(); }
  void reserve(std::size_t positions, std::size_t triangles);

  // normals / uvs may be null: that triangle has none in the file.
  void add_triangle(const Tri& tri, std::uint32_t material, const CornerNormals* normals,
                    const CornerUvs* uvs);

  std::size_t triangle_count() const { return mesh_.triangles.size(); }

  // Fills the corners that had no normal and hands the mesh over.
  Mesh finish();

 private:
  Mesh mesh_;
  std::vector<std::uint8_t> normal_given_;  // per triangle, once any triangle had normals
  bool any_normals_ = false;
  bool any_uvs_ = false;
};

// The unit normal of a counter-clockwise triangle; zero when it is degenerate.
Vec3 face_normal(Vec3 a, Vec3 b, Vec3 c);

// Puts the OBJ/PLY/OFF/Draco convention (v up) into glTF's (v down).
inline Vec2 flip_v(Vec2 uv) { return {uv.x, 1.0 - uv.y}; }

// Appends the material named "default" (white, metallic 0, roughness 1) and returns
// its index; readers call it when the file has no material for some triangle.
std::uint32_t add_default_material(Model& model);
Material default_material();

}  // namespace shardkit::io::detail
