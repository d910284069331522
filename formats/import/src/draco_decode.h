// Decoding Draco meshes into flat arrays, for .drc files and for glTF primitives
// with KHR_draco_mesh_compression (decoded here rather than by tinygltf, whose
// decoder trusts the file's indices and crashes on damaged ones).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <draco/mesh/mesh.h>

namespace shardkit::io::detail {

// A triangle mesh, or null with the reason in `error` ("point cloud" included).
std::unique_ptr<draco::Mesh> decode_draco_mesh(const std::uint8_t* data, std::size_t size,
                                               std::string& error);

// `components` numbers per point of `attribute`, as doubles (missing ones 0).
bool draco_point_values(const draco::Mesh& mesh, const draco::PointAttribute& attribute,
                        int components, std::vector<double>& out);

// The faces as point-index triples; false if one refers past the last point.
bool draco_faces(const draco::Mesh& mesh, std::vector<std::array<std::uint32_t, 3>>& out);

}  // namespace shardkit::io::detail
