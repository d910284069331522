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

}  // namespace shardkit::io::detail
