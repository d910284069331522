// The JSON side of a glTF file, shared by the readers that take extras and extensions
// from the document text: tinygltf's own copy of extras drops empty arrays (a part
// with no cut planes) and narrows integers to int, nlohmann keeps both.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace shardkit::io::detail {

using Json = nlohmann::json;

// Every check of a reader reports through this: false, with the message kept for the
// caller, which adds the file name.
struct Failure {
  std::string message;
  bool fail(std::string m) {
    message = std::move(m);
    return false;
  }
};

// The member `key` of an object; null when `object` is no object or lacks it.
const Json* member(const Json& object, const char* key);

// Whether the bytes start with the GLB magic (else they are .gltf JSON text).
bool is_glb(const std::vector<std::uint8_t>& bytes);

// The JSON text of a .gltf file or of a GLB's first chunk, parsed into `out`; false
// with the reason in `failure` when the chunk or the text is broken.
bool parse_document_json(const std::vector<std::uint8_t>& bytes, Json& out, Failure& failure);

// A GLB's first chunk, which holds the JSON text: a 12-byte header, then the chunk's
// length and type, then `size` bytes of text from `begin`.
struct GlbJsonChunk {
  std::size_t begin = 0, size = 0;
  std::uint32_t type = 0;  // kGlbJson in a valid file
};
inline constexpr std::uint32_t kGlbJson = 0x4E4F534A;  // "JSON"

// False when the file is too short for the chunk header or the chunk runs past the end.
bool find_glb_json_chunk(const std::vector<std::uint8_t>& glb, GlbJsonChunk& chunk);

// `glb` with `text` (padded with spaces to 4 bytes) as its JSON chunk and every later
// chunk unchanged.
std::vector<std::uint8_t> with_glb_json(const std::vector<std::uint8_t>& glb, const GlbJsonChunk& chunk,
                                        std::string text);

}  // namespace shardkit::io::detail
