// A rendered frame as data: what render's GL renderer fills and formats/ writes as
// EXR (and PNG previews). Channels are the EXR channels render writes.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "shardkit/vec.h"

namespace shardkit {

// Where an image's arrays are known to hold the background: every pixel outside
// [x0, x1) x [y0, y1) has, in every non-empty array, the background value (`colour`
// premultiplied, Z +inf, the rest 0). Set by the renderer that wrote the arrays: a
// renderer reusing the image writes only the pixels that changed, and the EXR writer
// does not compare those pixels to find its runs. Code that changes pixels of an
// image sets `known` false.
struct BackgroundOutside {
  bool known = false;
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  std::array<float, 4> colour{};
  bool contains(int x, int y) const { return x >= x0 && x < x1 && y >= y0 && y < y1; }
};

// Row 0 is the top of the image (EXR's and PNG's order). Arrays are width * height
// (colour and motion: 4 per pixel, normal and position: 3 per pixel); an empty array
// means the AOV is off.
struct FrameImage {
  int width = 0, height = 0;
  std::vector<float> rgba;          // linear, premultiplied alpha: R, G, B, A (written as half)
  std::vector<float> depth;         // Z: depth along the viewing axis (camera-space z, world units); +inf for background
  std::vector<float> normal;        // N.X, N.Y, N.Z: world-space unit normals; 0 for background
  std::vector<float> position;      // P.X, P.Y, P.Z: world position of the surface seen; 0 for background
  // Vector.X, .Y, .Z, .W: screen motion in pixels a frame, x right and y up (Blender's
  // vector pass): X, Y from the previous frame to this one, Z, W from this one to the
  // next; 0 for background.
  std::vector<float> motion;
  std::vector<std::uint32_t> id;    // id: the glTF node index of the part seen, 0 for background (written as uint)
  BackgroundOutside background;     // a hint: where the arrays hold the background (see above)
  // Standard and custom EXR attributes.
  std::array<double, 16> world_to_camera{};  // row-major 4x4
  std::array<double, 16> world_to_ndc{};     // row-major 4x4
  int frame = 0;
  std::string software;                       // tool and version
};

// The float channel groups of a FrameImage, in the order they are written and
// compared: the EXR channel names, the --aov name, the array and its stride. Every
// reader, writer and comparison walks this one table.
struct FloatChannelGroup {
  const char* aov;
  std::vector<float> FrameImage::*array;
  int components;
  const char* names[4];
};
inline constexpr FloatChannelGroup kFloatChannelGroups[] = {
    {"rgba", &FrameImage::rgba, 4, {"R", "G", "B", "A"}},
    {"z", &FrameImage::depth, 1, {"Z"}},
    {"n", &FrameImage::normal, 3, {"N.X", "N.Y", "N.Z"}},
    {"p", &FrameImage::position, 3, {"P.X", "P.Y", "P.Z"}},
    {"v", &FrameImage::motion, 4, {"Vector.X", "Vector.Y", "Vector.Z", "Vector.W"}},
};

// Every array is empty or holds `components` values for each of width * height pixels.
inline bool arrays_fit(const FrameImage& im) {
  const std::size_t n = std::size_t(im.width > 0 ? im.width : 0) * std::size_t(im.height > 0 ? im.height : 0);
  for (const FloatChannelGroup& g : kFloatChannelGroups) {
    const std::size_t size = (im.*g.array).size();
    if (size != 0 && size != n * std::size_t(g.components)) return false;
  }
  return im.id.empty() || im.id.size() == n;
}

// An image decoded for texturing: 8-bit RGBA, row 0 at the top.
struct DecodedImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;
};

}  // namespace shardkit
