// Taking a GLB apart and putting it back, to make damaged inputs in a test: patch a
// node matrix, an accessor count or one float of the binary chunk, then write it.
// Header-only, by hand (no Shardkit reader), so a reader bug cannot hide in it.
#pragma once

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace shardkit::test {

struct Glb {
  nlohmann::json json;
  std::vector<std::uint8_t> bin;
};

inline std::uint32_t glb_u32(const std::string& b, std::size_t at) {
  std::uint32_t v;
  std::memcpy(&v, b.data() + at, 4);
  return v;
}

// A GLB's JSON and BIN chunks (the BIN chunk empty when there is none).
inline Glb split_glb(const std::string& bytes) {
  Glb out;
  const std::uint32_t json_length = glb_u32(bytes, 12);
  out.json = nlohmann::json::parse(bytes.substr(20, json_length));
  const std::size_t bin_at = 20 + json_length;
  if (bytes.size() >= bin_at + 8) {
    const std::uint32_t bin_length = glb_u32(bytes, bin_at);
    out.bin.assign(bytes.begin() + std::ptrdiff_t(bin_at + 8),
                   bytes.begin() + std::ptrdiff_t(bin_at + 8 + bin_length));
  }
  return out;
}

inline void put_u32(std::string& out, std::uint32_t v) {
  out.append(reinterpret_cast<const char*>(&v), 4);
}

// The GLB of `glb`: the JSON padded with spaces, the BIN chunk with zeros; the
// buffer's byteLength set to the BIN chunk's.
inline std::string join_glb(Glb glb) {
  if (!glb.bin.empty()) glb.json["buffers"][0]["byteLength"] = glb.bin.size();
  std::string json = glb.json.dump();
  while (json.size() % 4) json += ' ';
  std::vector<std::uint8_t> bin = glb.bin;
  while (bin.size() % 4) bin.push_back(0);
  std::string out = "glTF";
  put_u32(out, 2);
  put_u32(out, std::uint32_t(12 + 8 + json.size() + (bin.empty() ? 0 : 8 + bin.size())));
  put_u32(out, std::uint32_t(json.size()));
  out += "JSON";
  out += json;
  if (!bin.empty()) {
    put_u32(out, std::uint32_t(bin.size()));
    out += std::string("BIN\0", 4);
    out.append(bin.begin(), bin.end());
  }
  return out;
}

// Where element `element`'s component `component` of a float accessor lies in BIN.
inline std::size_t float_offset(const Glb& glb, int accessor, std::size_t element, int component) {
  const nlohmann::json& a = glb.json["accessors"][accessor];
  const nlohmann::json& view = glb.json["bufferViews"][a["bufferView"].get<int>()];
  const int components = a["type"] == "VEC2" ? 2 : (a["type"] == "VEC3" ? 3 : (a["type"] == "VEC4" ? 4 : 1));
  const std::size_t stride = view.value("byteStride", std::size_t(4 * components));
  return view.value("byteOffset", std::size_t(0)) + a.value("byteOffset", std::size_t(0)) +
         element * stride + 4 * std::size_t(component);
}

inline void set_float(Glb& glb, int accessor, std::size_t element, int component, float value) {
  std::memcpy(glb.bin.data() + float_offset(glb, accessor, element, component), &value, 4);
}

inline void put_f32(std::vector<std::uint8_t>& out, float v) {
  const auto* p = reinterpret_cast<const std::uint8_t*>(&v);
  out.insert(out.end(), p, p + 4);
}

// A unit cube as one GLB: node 0 "Cube" (identity matrix) shows mesh 0, whose
// primitive has POSITION (accessor 0, 8 vertices), TEXCOORD_0 (accessor 1) and
// unsigned short indices (accessor 2, 36).
inline Glb cube_glb() {
  Glb glb;
  for (int i = 0; i < 8; ++i) {
    for (int k = 0; k < 3; ++k) put_f32(glb.bin, float(i >> k & 1));
  }
  for (int i = 0; i < 8; ++i) {
    put_f32(glb.bin, float(i & 1));
    put_f32(glb.bin, float(i >> 1 & 1));
  }
  const int quads[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
  for (const auto& q : quads) {
    for (int k : {0, 1, 2, 0, 2, 3}) {
      const std::uint16_t v = std::uint16_t(q[k]);
      glb.bin.push_back(std::uint8_t(v & 0xff));
      glb.bin.push_back(std::uint8_t(v >> 8));
    }
  }
  glb.json = {
      {"asset", {{"version", "2.0"}}},
      {"scene", 0},
      {"scenes", {{{"nodes", {0}}}}},
      {"nodes", {{{"name", "Cube"}, {"mesh", 0}, {"matrix", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}}}}},
      {"meshes", {{{"primitives", {{{"attributes", {{"POSITION", 0}, {"TEXCOORD_0", 1}}}, {"indices", 2}}}}}}},
      {"accessors",
       {{{"bufferView", 0}, {"componentType", 5126}, {"count", 8}, {"type", "VEC3"},
         {"min", {0, 0, 0}}, {"max", {1, 1, 1}}},
        {{"bufferView", 1}, {"componentType", 5126}, {"count", 8}, {"type", "VEC2"}},
        {{"bufferView", 2}, {"componentType", 5123}, {"count", 36}, {"type", "SCALAR"}}}},
      {"bufferViews",
       {{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", 96}},
        {{"buffer", 0}, {"byteOffset", 96}, {"byteLength", 64}},
        {{"buffer", 0}, {"byteOffset", 160}, {"byteLength", 72}}}},
      {"buffers", {{{"byteLength", 232}}}},
  };
  return glb;
}

}  // namespace shardkit::test
