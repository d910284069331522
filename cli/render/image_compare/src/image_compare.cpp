// Channel-by-channel comparison of two FrameImages (rules in image_compare.h). Each
// channel is a strided view into its interleaved array, so colour, depth and normals
// share one loop.
#include "shardkit/render/image_compare.h"
#include "shardkit/guard.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <exception>
#include <limits>
#include <string>
#include <vector>

namespace shardkit::render {
namespace {

// |a - b|, with equal values (inf == inf, NaN and NaN) at 0 and a non-finite value
// against a different one at +inf (inf - finite would be inf anyway; NaN would not).
double difference(double a, double b) {
  if (a == b || (std::isnan(a) && std::isnan(b))) return 0;
  if (!std::isfinite(a) || !std::isfinite(b)) return std::numeric_limits<double>::infinity();
  return std::abs(a - b);
}

// One channel of both images: element i of the channel is at data[i * stride + offset].
struct ChannelView {
  const char* name;
  int stride, offset;
  bool in_a, in_b;
  const float* fa;
  const float* fb;
  const std::uint32_t* ua = nullptr;  // id only
  const std::uint32_t* ub = nullptr;
  std::vector<float> FrameImage::*array = nullptr;  // where its difference goes (float channels)

  double diff(std::size_t i) const {
    if (ua) return ua[i] == ub[i] ? 0.0 : 1.0;
    const std::size_t at = i * std::size_t(stride) + std::size_t(offset);
    return difference(fa[at], fb[at]);
  }
};

std::vector<ChannelView> channels(const FrameImage& a, const FrameImage& b) {
  std::vector<ChannelView> out;
  for (const FloatChannelGroup& g : kFloatChannelGroups) {
    const bool in_a = !(a.*g.array).empty(), in_b = !(b.*g.array).empty();
    for (int c = 0; c < g.components; ++c)
      out.push_back({g.names[c], g.components, c, in_a, in_b, (a.*g.array).data(), (b.*g.array).data(), nullptr,
                     nullptr, g.array});
  }
  out.push_back({"id", 1, 0, !a.id.empty(), !b.id.empty(), nullptr, nullptr, a.id.data(), b.id.data()});
  return out;
}

std::string size_text(const FrameImage& im) {
  return std::to_string(im.width) + "x" + std::to_string(im.height);
}

ChannelDiff measure(const ChannelView& v, std::size_t pixels) {
  ChannelDiff d{v.name, 0, 0, 0};
  double sum = 0;
  for (std::size_t i = 0; i < pixels; ++i) {
    const double e = v.diff(i);
    if (e == 0) continue;
    ++d.differing_pixels;
    sum += e * e;
    d.max_abs = std::max(d.max_abs, e);
  }
  d.rmse = pixels > 0 ? std::sqrt(sum / double(pixels)) : 0;
  return d;
}

Result<std::vector<ChannelDiff>> compare(const FrameImage& a, const FrameImage& b) {
  if (a.width != b.width || a.height != b.height) {
    return input_error("image sizes differ: " + size_text(a) + " vs " + size_text(b));
  }
  if (!arrays_fit(a) || !arrays_fit(b)) {
    return internal_error("image arrays do not match the image size " + size_text(a));
  }
  const std::size_t pixels = std::size_t(std::max(a.width, 0)) * std::size_t(std::max(a.height, 0));
  std::vector<ChannelDiff> out;
  for (const ChannelView& v : channels(a, b)) {
    if (v.in_a != v.in_b) {
      return input_error(std::string("channel ") + v.name + " is in the " +
                         (v.in_a ? "first" : "second") + " image only");
    }
    if (v.in_a) out.push_back(measure(v, pixels));
  }
  return out;
}

// Fills out[i * stride + offset] with the channel's differences.
void fill(const ChannelView& v, std::size_t pixels, float* out) {
  for (std::size_t i = 0; i < pixels; ++i) {
    out[i * std::size_t(v.stride) + std::size_t(v.offset)] = static_cast<float>(v.diff(i));
  }
}

}  // namespace

Result<std::vector<ChannelDiff>> compare_images(const FrameImage& a, const FrameImage& b) {
  return guard("", "comparing images", [&] { return compare(a, b); });
}

FrameImage difference_image(const FrameImage& a, const FrameImage& b) {
  FrameImage out;
  try {
    if (a.width != b.width || a.height != b.height || !arrays_fit(a) || !arrays_fit(b)) return out;
    out.width = a.width;
    out.height = a.height;
    out.frame = a.frame;
    out.world_to_camera = a.world_to_camera;
    out.world_to_ndc = a.world_to_ndc;
    out.software = a.software;
    const std::size_t pixels = std::size_t(a.width) * std::size_t(a.height);
    for (const ChannelView& v : channels(a, b)) {
      if (!v.in_a || !v.in_b) continue;
      if (v.ua) {
        out.id.resize(pixels);
        for (std::size_t i = 0; i < pixels; ++i) out.id[i] = v.diff(i) == 0 ? 0u : 1u;
      } else {
        std::vector<float>& target = out.*v.array;
        target.resize(pixels * std::size_t(v.stride));
        fill(v, pixels, target.data());
      }
    }
  } catch (...) {
    return FrameImage{};  // out of memory: the empty image, as for mismatched sizes
  }
  return out;
}

}  // namespace shardkit::render
