// Parsing glTF / GLB bytes with tinygltf: images kept encoded, side files read from
// the base directory without shell expansion. Draco primitives are decoded later, by
// gltf_draco.cpp.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "tiny_gltf_config.h"

namespace shardkit::io::detail {

// False with a one-line message in `error`; tinygltf's warnings go to `warnings`.
bool load_gltf(const std::vector<std::uint8_t>& bytes, bool binary, const std::string& base_dir,
               tinygltf::Model& model, std::string& error, std::vector<std::string>& warnings);

}  // namespace shardkit::io::detail
