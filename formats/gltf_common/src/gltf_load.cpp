// This is also the one translation unit that compiles tinygltf (Debian's
// libtinygltf.so is not linked). It has to be this one, the file every glTF reader
// calls: Debian's libdraco.so exports a tinygltf of its own, built with other switches,
// and a linker that has seen libdraco.so first takes those definitions unless the
// object that holds ours is pulled in anyway (by load_gltf). A separate
// implementation file was not: fracture crashed in tinygltf's destructors.
//
// Images are never decoded: readers keep the encoded bytes (keep_encoded below), so
// stb_image is not compiled in; other files include tiny_gltf_config.h, which repeats
// those switches. TINYGLTF_ENABLE_DRACO is deliberately off: tinygltf's Draco decoder
// indexes accessors and decoded attributes without checks and crashes on damaged
// files, so read_gltf decodes KHR_draco_mesh_compression itself (gltf_draco.cpp).
#define TINYGLTF_IMPLEMENTATION
#include "gltf_load.h"

#include <filesystem>
#include <sstream>

#include "gltf_draco_json.h"
#include "shardkit/io/read_file.h"

namespace shardkit::io::detail {
namespace {

// Keeps the encoded bytes: writers embed them as they are, and nothing here needs
// pixels. tinygltf 2.7 hands over an image's bufferView bytes without checking them
// against its buffer (a fuzzed GLB read past the end of the heap block), so they are
// checked here: user_data is the model being loaded, whose buffers and views are
// parsed before the images.
bool keep_encoded(tinygltf::Image* image, const int index, std::string* err, std::string*, int, int,
                  const unsigned char* bytes, int size, void* user_data) {
  const auto* model = static_cast<const tinygltf::Model*>(user_data);
  if (image->bufferView >= 0) {
    const tinygltf::BufferView& view = model->bufferViews[std::size_t(image->bufferView)];  // checked by tinygltf
    const std::size_t buffer_bytes = model->buffers[std::size_t(view.buffer)].data.size();
    if (view.byteOffset > buffer_bytes || view.byteLength > buffer_bytes - view.byteOffset || size < 0) {
      if (err) {
        *err += "image " + std::to_string(index) + ": bufferView " + std::to_string(image->bufferView) +
                " holds bytes " + std::to_string(view.byteOffset) + " to " +
                std::to_string(view.byteOffset + view.byteLength) + ", beyond its buffer's " +
                std::to_string(buffer_bytes) + "\n";
      }
      return false;
    }
  }
  image->image.assign(bytes, bytes + size);
  image->as_is = true;
  return true;
}

bool file_exists(const std::string& path, void*) {
  std::error_code ec;
  return std::filesystem::is_regular_file(path, ec);
}

// tinygltf's default expands paths with wordexp, which would run `$(...)` found in a
// URI; paths are used as written instead.
std::string expand_nothing(const std::string& path, void*) { return path; }

bool read_file(std::vector<unsigned char>* out, std::string* err, const std::string& path, void*) {
  std::string why;
  if (read_whole_file(path, *out, why)) return true;
  if (err) *err += "cannot read " + path + ": " + why + "\n";
  return false;
}

bool refuse_write(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
  if (err) *err += "the reader writes no files\n";
  return false;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
    if (!line.empty()) out.push_back(line);
  }
  return out;
}

}  // namespace

bool load_gltf(const std::vector<std::uint8_t>& bytes, bool binary, const std::string& base_dir,
               tinygltf::Model& model, std::string& error, std::vector<std::string>& warnings) {
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(keep_encoded, &model);
  loader.SetFsCallbacks({file_exists, expand_nothing, read_file, refuse_write, nullptr});
  std::vector<std::uint8_t> rewritten;
  const std::vector<std::uint8_t>& input =
      drop_draco_indices(bytes, binary, rewritten) ? rewritten : bytes;
  std::string err, warn;
  bool ok = binary ? loader.LoadBinaryFromMemory(&model, &err, &warn, input.data(),
                                                 static_cast<unsigned int>(input.size()), base_dir)
                   : loader.LoadASCIIFromString(&model, &err, &warn,
                                                reinterpret_cast<const char*>(input.data()),
                                                static_cast<unsigned int>(input.size()), base_dir);
  warnings = lines(warn);
  if (ok) return true;
  std::vector<std::string> messages = lines(err);
  error.clear();
  for (const std::string& m : messages) error += (error.empty() ? "" : "; ") + m;
  if (error.empty()) error = binary ? "cannot parse GLB" : "cannot parse glTF";
  return false;
}

bool load_document(const std::vector<std::uint8_t>& bytes, const std::string& base_dir,
                   GltfDocument& doc, std::string& error) {
  if (bytes.size() > 0xFFFFFFFFu) {
    error = "file too large for glTF";
    return false;
  }
  std::vector<std::string> warnings;
  if (!load_gltf(bytes, is_glb(bytes), base_dir, doc.gltf, error, warnings)) return false;
  Failure failure;
  if (!parse_document_json(bytes, doc.json, failure)) {
    error = failure.message;
    return false;
  }
  return true;
}

}  // namespace shardkit::io::detail
