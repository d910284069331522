// PNG previews (rules in png_preview.h) through stb_image_write. This is the one
// translation unit that compiles stb_image_write: gltf_load.cpp compiles tinygltf with
// TINYGLTF_NO_STB_IMAGE_WRITE. The functions are made static so they cannot clash
// with another copy linked into the same program. stb's own deflate (its level 8)
// took about 100 ms of a 1080p preview here; the image data is deflated by ISA-L's
// igzip at level 1 instead, as the EXR's ZIP blocks are (and the files came out
// smaller: 314,079 bytes against 381,269 for the benchmark torus's preview).
#include "shardkit/io/png_preview.h"
#include "shardkit/guard.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

#include "zlib_level1.h"

namespace {

// stb_image_write's zlib hook: `data` as one zlib stream in memory from malloc (stb
// frees it), or null, which stb reports as a failure.
unsigned char* isal_zlib_compress(unsigned char* data, int data_len, int* out_len, int /*quality*/) {
  thread_local std::vector<std::uint8_t> scratch = shardkit::io::detail::zlib_level1_scratch();
  const std::size_t capacity = std::size_t(data_len) + std::size_t(data_len) / 8 + 1024;  // past deflate's worst case
  auto* out = static_cast<unsigned char*>(std::malloc(capacity));
  if (out == nullptr) return nullptr;
  const std::size_t size = shardkit::io::detail::zlib_level1(data, std::size_t(data_len), out, capacity, scratch);
  if (size == 0) {
    std::free(out);
    return nullptr;
  }
  *out_len = static_cast<int>(size);
  return out;
}

}  // namespace

#define STBIW_ZLIB_COMPRESS isal_zlib_compress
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

// linear_to_srgb8 as a lookup: first[k] is the least double that linear_to_srgb8 takes
// to k or more (the function only grows), found bit by bit on the doubles' ordered bit
// patterns. The same values as the function, at a binary search each instead of a pow.
class SrgbTable {
 public:
  SrgbTable() {
    for (int k = 1; k < 256; ++k) {
      std::uint64_t lo = 0, hi = std::bit_cast<std::uint64_t>(1.0);  // f(lo) < k <= f(hi)
      while (hi - lo > 1) {
        const std::uint64_t mid = lo + (hi - lo) / 2;
        (linear_to_srgb8(std::bit_cast<double>(mid)) >= k ? hi : lo) = mid;
      }
      first_[std::size_t(k - 1)] = std::bit_cast<double>(hi);
    }
  }
  std::uint8_t operator()(double v) const {
    if (!(v > 0)) return 0;  // also NaN
    return std::uint8_t(std::upper_bound(first_.begin(), first_.end(), v) - first_.begin());
  }

 private:
  std::array<double, 255> first_{};
};

std::vector<std::uint8_t> straight_srgb_pixels(const FrameImage& im) {
  const std::size_t pixels = std::size_t(im.width) * std::size_t(im.height);
  std::vector<std::uint8_t> out(pixels * 4);
  for (std::size_t i = 0; i < pixels; ++i) {
    const float* p = &im.rgba[4 * i];
    const double a = std::isnan(p[3]) ? 0.0 : std::clamp(double(p[3]), 0.0, 1.0);
    for (int c = 0; c < 3; ++c) out[4 * i + c] = a > 0 ? table_srgb8(p[c] / a) : 0;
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

std::uint8_t table_srgb8(double v) {
  static const SrgbTable table;
  return table(v);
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
