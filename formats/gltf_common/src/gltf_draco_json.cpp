#include "gltf_draco_json.h"

#include <algorithm>
#include <string>

#include <nlohmann/json.hpp>

#include "glb_json.h"

namespace shardkit::io::detail {
namespace {

using nlohmann::json;

// Removes `indices` from every Draco primitive; true if one changed.
bool drop_in(json& gltf) {
  bool changed = false;
  if (!gltf.is_object() || !gltf.contains("meshes") || !gltf["meshes"].is_array()) return false;
  for (json& mesh : gltf["meshes"]) {
    if (!mesh.is_object() || !mesh.contains("primitives") || !mesh["primitives"].is_array()) continue;
    for (json& prim : mesh["primitives"]) {
      if (!prim.is_object() || !prim.contains("extensions") || !prim["extensions"].is_object()) {
        continue;
      }
      if (prim["extensions"].contains("KHR_draco_mesh_compression") && prim.contains("indices")) {
        prim.erase("indices");
        changed = true;
      }
    }
  }
  return changed;
}

// GLB: the JSON chunk rewritten, the binary chunk as it was.
bool rewrite_glb(const std::vector<std::uint8_t>& bytes, std::vector<std::uint8_t>& out) {
  GlbJsonChunk chunk;
  if (!find_glb_json_chunk(bytes, chunk) || chunk.type != kGlbJson) return false;
  const auto text = bytes.begin() + std::ptrdiff_t(chunk.begin);
  json gltf = json::parse(text, text + std::ptrdiff_t(chunk.size), nullptr, false);
  if (gltf.is_discarded() || !drop_in(gltf)) return false;
  out = with_glb_json(bytes, chunk, gltf.dump());
  return true;
}

}  // namespace

bool drop_draco_indices(const std::vector<std::uint8_t>& bytes, bool binary,
                        std::vector<std::uint8_t>& out) {
  static const char kName[] = "KHR_draco_mesh_compression";
  // Most files have no Draco at all: do not parse them twice.
  auto end = bytes.end();
  if (std::search(bytes.begin(), end, kName, kName + sizeof kName - 1) == end) return false;
  if (binary) return rewrite_glb(bytes, out);
  json gltf = json::parse(bytes.begin(), bytes.end(), nullptr, false);
  if (gltf.is_discarded() || !drop_in(gltf)) return false;
  std::string text = gltf.dump();
  out.assign(text.begin(), text.end());
  return true;
}

}  // namespace shardkit::io::detail
