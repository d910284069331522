// Texture decoding through stb_image. This is the one translation unit that compiles
// stb_image (gltf_load.cpp compiles tinygltf with TINYGLTF_NO_STB_IMAGE); STBI_ONLY_PNG
// and STBI_ONLY_JPEG keep the decoder to the two formats glTF allows, and static
// functions keep it private to this file.
#include "shardkit/io/decode_image.h"
#include "shardkit/guard.h"

#include <climits>
#include <cstddef>
#include <exception>
#include <string>

#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_STATIC
#define STBI_ONLY_PNG
#define STBI_ONLY_JPEG
#define STBI_NO_STDIO
#define STBI_FAILURE_USERMSG
#include <stb_image.h>

namespace shardkit::io {
namespace {

std::string label(const Image& image) { return "image '" + image.name + "'"; }

// stb_image's reason is kept per thread; read it right after the failed call.
Result<DecodedImage> decode(const Image& image) {
  if (image.bytes.empty()) return input_error(label(image) + ": cannot decode: no bytes");
  if (image.bytes.size() > std::size_t(INT_MAX)) return input_error(label(image) + ": too large");
  int w = 0, h = 0, channels = 0;
  stbi_uc* pixels = stbi_load_from_memory(image.bytes.data(), static_cast<int>(image.bytes.size()),
                                          &w, &h, &channels, 4);
  if (!pixels) {
    const char* why = stbi_failure_reason();
    return input_error(label(image) + ": cannot decode: " + (why ? why : "unknown reason"));
  }
  DecodedImage out;
  out.width = w;
  out.height = h;
  try {
    out.rgba.assign(pixels, pixels + std::size_t(w) * std::size_t(h) * 4);
  } catch (...) {
    stbi_image_free(pixels);
    throw;
  }
  stbi_image_free(pixels);
  return out;
}

}  // namespace

Result<DecodedImage> decode_image(const Image& image) {
  return guard(label(image), "decoding", [&] { return decode(image); });
}

}  // namespace shardkit::io
