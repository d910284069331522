// glTF materials onto Model materials, taking along only the images they use.
#pragma once

#include <string>

#include "tiny_gltf_config.h"

#include "shardkit/model.h"

namespace shardkit::io::detail {

// Appends one Model material per glTF material, in glTF order (so a primitive's
// material index carries over), plus the base-colour images they reference.
void convert_gltf_materials(const tinygltf::Model& gltf, const std::string& file, Model& model);

// The TEXCOORD set a material's base colour texture reads (0 when it has none).
int base_color_texcoord(const tinygltf::Model& gltf, int material);

}  // namespace shardkit::io::detail
