// The pieces of the glTF writer that the parts writer (write_gltf.cpp) and the
// animation writer (write_animation.cpp) share: the JSON type, the binary buffer and
// accessor lists, and one encode path that both containers (GLB, .gltf) go through.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "shardkit/io/byte_pieces.h"
#include "shardkit/io/write_gltf.h"
#include "shardkit/progress.h"
#include "shardkit/model.h"
#include "shardkit/result.h"

namespace shardkit::io::detail {

using Json = nlohmann::ordered_json;

constexpr int kArrayBuffer = 34962;
constexpr int kElementArrayBuffer = 34963;
constexpr int kFloat = 5126;
constexpr int kUnsignedShort = 5123;
constexpr int kUnsignedInt = 5125;

// The binary buffer: one bufferView per accessor or image, each starting 4-aligned.
// One view per accessor because views shared by vertex attributes would need byteStride.
// The views are kept as JSON text (json_text.h), comma-separated.
struct BinaryBuffer {
  // The parts' data comes first and is written from where it lies (their primitives),
  // so it is only counted here: `base` bytes, a multiple of 4. `bytes` follows it.
  std::size_t base = 0;
  std::vector<std::uint8_t> bytes;
  std::string views;
  std::size_t view_count = 0;

  std::size_t size() const { return base + bytes.size(); }

  // target 0 writes no "target" (images, animation and extension data).
  int add_view(const void* data, std::size_t size, int target) {
    bytes.resize((bytes.size() + 3) & ~std::size_t{3}, 0);
    append_view_text(views, view_count, base + bytes.size(), size, target);
    const auto* p = static_cast<const std::uint8_t*>(data);
    bytes.insert(bytes.end(), p, p + size);
    return static_cast<int>(view_count++);
  }

  template <class T>
  int add_view(const std::vector<T>& values, int target) {
    return add_view(values.data(), values.size() * sizeof(T), target);
  }

  // {"buffer":0,"byteOffset":...} appended to `out`, after a comma unless out is empty.
  static void append_view_text(std::string& out, std::size_t index, std::size_t offset, std::size_t size, int target);
};

struct Accessors {
  std::string list;  // JSON text, comma-separated
  std::size_t count = 0;

  // bounds: min then max, `components` numbers each (POSITION and time accessors).
  int add(int view, int component_type, std::size_t count, const char* type, const double* bounds = nullptr,
          int components = 0);
  static void append_text(std::string& out, std::size_t index, int view, int component_type, std::size_t count,
                          const char* type, const double* bounds, int components);
};

// Adds what goes beyond the parts scene (animations, extensions) to the document. It
// runs after nodes, materials and images; what it adds to the buffer and accessors
// follows the parts' own.
using DocumentExtension = std::function<Status(Json& gltf, BinaryBuffer&, Accessors&)>;

// Checks the scene, builds the document (generator "shardkit TOOL VERSION"), lets
// `extend` add to it (may be empty) and serialises it; `progress` hears of each part.
// Throws only what the JSON library or the allocator throws; callers wrap it in
// shardkit::guard.
Result<BytePieces> encode_document(const PartsScene& scene, GltfContainer container, const std::string& tool,
                                   const DocumentExtension& extend, const Progress& progress = {});

// .gltf (any case) gives the text container; anything else, and "-", GLB.
GltfContainer container_for_path(const std::string& path);

// Stages encoded bytes into `outputs`; an encoding error is prefixed with the path.
Status write_encoded(const std::string& path, const Result<BytePieces>& bytes, OutputSet& outputs);

// The pieces joined, for callers that want one buffer (encode_*_scene).
Result<std::vector<std::uint8_t>> joined(Result<BytePieces>&& bytes);

}  // namespace shardkit::io::detail
