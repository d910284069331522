// KHR_draco_mesh_compression primitives, decoded from tinygltf's loaded buffers.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "tiny_gltf_config.h"

namespace shardkit::io::detail {

struct DracoPrimitive {
  std::vector<double> positions, normals, uvs;  // 3, 3 and 2 per point (or empty)
  std::vector<std::array<std::uint32_t, 3>> triangles;
};

// `uv_set` picks TEXCOORD_n. False with a message in `error`.
bool decode_draco_primitive(const tinygltf::Model& gltf, const tinygltf::Value& extension,
                            int uv_set, DracoPrimitive& out, std::string& error);

}  // namespace shardkit::io::detail
