#include "gltf_draco_json.h"

#include <algorithm>
#include <cstring>
#include <string>

#include <nlohmann/json.hpp>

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

std::uint32_t u32(const std::uint8_t* p) {
  std::uint32_t v;
  std::memcpy(&v, p, 4);
  return v;
}

void put_u32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  std::uint8_t raw[4];
  std::memcpy(raw, &v, 4);
  out.insert(out.end(), raw, raw + 4);
}

// GLB: 12-byte header, then the JSON chunk (length, "JSON", text), then the rest.
bool rewrite_glb(const std::vector<std::uint8_t>& bytes, std::vector<std::uint8_t>& out) {
  if (bytes.size() < 20 || u32(bytes.data() + 16) != 0x4E4F534A) return false;
  std::uint64_t json_size = u32(bytes.data() + 12);
  if (20 + json_size > bytes.size()) return false;
  json gltf = json::parse(bytes.begin() + 20, bytes.begin() + 20 + json_size, nullptr, false);
  if (gltf.is_discarded() || !drop_in(gltf)) return false;
  std::string text = gltf.dump();
  while (text.size() % 4 != 0) text += ' ';
  std::size_t rest = 20 + json_size;
  out.assign(bytes.begin(), bytes.begin() + 8);  // magic and version
  put_u32(out, static_cast<std::uint32_t>(20 + text.size() + (bytes.size() - rest)));
  put_u32(out, static_cast<std::uint32_t>(text.size()));
  put_u32(out, 0x4E4F534A);
  out.insert(out.end(), text.begin(), text.end());
  out.insert(out.end(), bytes.begin() + rest, bytes.end());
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
