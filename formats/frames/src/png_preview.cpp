// PNG previews (rules in png_preview.h) through stb_image_write. This is the one
// translation unit that compiles stb_image_write: gltf_load.cpp compiles tinygltf with
// TINYGLTF_NO_STB_IMAGE_WRITE. The functions are made static so they cannot clash
// with another copy linked into the same program.
#include "shardkit/io/png_preview.h"
#include "shardkit/guard.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <exception>
#include <string>
#include <vector>

#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STB_IMAGE_WRITE_STATIC
#include <stb_image_write.h>

#include "shardkit/io/output_set.h"

namespace shardkit::io {
namespace {

std::uint8_t to8(double v) {
  if (!(v > 0)) return 0;  // also NaN
  if (v >= 1) return 255;
  return static_cast<std::uint8_t>(std::lround(v * 255.0));
}

// stb calls this with each piece of the encoded file.
void append(void* context, void* data, int size) {
  auto* out = static_cast<std::vector<std::uint8_t>*>(context);
  const auto* bytes = static_cast<const std::uint8_t*>(data);
  out->insert(out->end(), bytes, bytes + size);
}

std::vector<std::uint8_t> straight_srgb_pixels(const FrameImage& im) {
  const std::size_t pixels = std::size_t(im.width) * std::size_t(im.height);
  std::vector<std::uint8_t> out(pixels * 4);
  for (std::size_t i = 0; i < pixels; ++i) {
    const float* p = &im.rgba[4 * i];
    const double a = std::isnan(p[3]) ? 0.0 : std::clamp(double(p[3]), 0.0, 1.0);
    for (int c = 0; c < 3; ++c) out[4 * i + c] = a > 0 ? linear_to_srgb8(p[c] / a) : 0;
    out[4 * i + 3] = to8(a);
  }
  return out;
}

Result<std::vector<std::uint8_t>> encode(const FrameImage& im) {
  if (im.width <= 0 || im.height <= 0 || im.rgba.empty() ||
      im.rgba.size() != std::size_t(im.width) * std::size_t(im.height) * 4) {
    return internal_error("PNG preview: the frame has no colour of size " + std::to_string(im.width) +
                          "x" + std::to_string(im.height));
  }
  if (im.width > (1 << 24) / 4 || im.height > (1 << 24)) {
    return internal_error("PNG preview: frame too large");
  }
  const std::vector<std::uint8_t> pixels = straight_srgb_pixels(im);
  std::vector<std::uint8_t> png;
  if (!stbi_write_png_to_func(append, &png, im.width, im.height, 4, pixels.data(), im.width * 4)) {
    return internal_error("PNG preview: encoding failed");
  }
  return png;
}

}  // namespace

std::uint8_t linear_to_srgb8(double v) {
  if (!(v > 0)) return 0;
  if (v >= 1) return 255;
  const double s = v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1 / 2.4) - 0.055;
  return to8(s);
}

Result<std::vector<std::uint8_t>> encode_png_preview(const FrameImage& image) {
  return guard("PNG preview", "encoding", [&] { return encode(image); });
}

Status write_png_preview(const FrameImage& image, const std::string& path, OutputSet& outputs) {
  Result<std::vector<std::uint8_t>> png = encode_png_preview(image);
  if (!png) return Error{png.error().kind, path + ": " + png.error().message};
  return guard(path, "writing", [&] { return outputs.stage(path, *png); });
}

Status write_png_preview(const FrameImage& image, const std::string& path) {
  return write_alone([&](OutputSet& outputs) { return write_png_preview(image, path, outputs); });
}

}  // namespace shardkit::io
