// Parsing glTF / GLB bytes with tinygltf: images kept encoded, side files read from
// the base directory without shell expansion. Draco primitives are decoded later, by
// gltf_draco.cpp.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "glb_json.h"
#include "tiny_gltf_config.h"

namespace shardkit::io::detail {

// False with a one-line message in `error`; tinygltf's warnings go to `warnings`.
bool load_gltf(const std::vector<std::uint8_t>& bytes, bool binary, const std::string& base_dir,
               tinygltf::Model& model, std::string& error, std::vector<std::string>& warnings);

// One parse of a file, seen two ways: tinygltf's model (meshes, accessors, nodes) and
// the document's JSON (extras and extensions, exactly as written).
struct GltfDocument {
  tinygltf::Model gltf;
  Json json;
};

// Both views of `bytes` (GLB or .gltf, told apart by the magic); false with a one-line
// message in `error` (tinygltf's warnings are dropped: no reader depends on them).
bool load_document(const std::vector<std::uint8_t>& bytes, const std::string& base_dir,
                   GltfDocument& doc, std::string& error);

}  // namespace shardkit::io::detail
