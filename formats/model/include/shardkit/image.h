// A rendered frame as data: what render's GL renderer fills and formats/ writes as
// EXR (and PNG previews). Channels are the EXR channels render writes.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "shardkit/vec.h"

namespace shardkit {

// Row 0 is the top of the image (EXR's and PNG's order). Arrays are width * height
// (colour: 4 per pixel, normal and position: 3 per pixel); an empty array means the
// AOV is off.
struct FrameImage {
  int width = 0, height = 0;
  std::vector<float> rgba;          // linear, premultiplied alpha: R, G, B, A (written as half)
  std::vector<float> depth;         // Z: depth along the viewing axis (camera-space z, world units); +inf for background
  std::vector<float> normal;        // N.X, N.Y, N.Z: world-space unit normals; 0 for background
  std::vector<float> position;      // P.X, P.Y, P.Z: world position of the surface seen; 0 for background
  std::vector<std::uint32_t> id;    // id: the glTF node index of the part seen, 0 for background (written as uint)
  // Standard and custom EXR attributes.
  std::array<double, 16> world_to_camera{};  // row-major 4x4
  std::array<double, 16> world_to_ndc{};     // row-major 4x4
  int frame = 0;
  std::string software;                       // tool and version
};

// An image decoded for texturing: 8-bit RGBA, row 0 at the top.
struct DecodedImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;
};

}  // namespace shardkit
