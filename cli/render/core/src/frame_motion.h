// The baked animation between and around its frames: the parts' poses at any time
// (for --motion-blur's sub-frames) and, per id, the transforms the motion-vector pass
// needs (for the Vector AOV).
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "shardkit/track.h"
#include "shardkit/vec.h"

namespace shardkit::render {

// Which piece track moves each part (-1: none, the part stays at rest).
struct PartAnimation {
  std::vector<int> piece_of_part;
  std::vector<Vec3> rest_translation;
  std::size_t scenery_count = 0;  // after the parts, never moved
};

// The model matrix of every part, then the identity for every scenery, at `time` in
// frames, clamped to the track (glTF players hold the first and last keys). Between
// keys: translation linear, rotation slerp, as glTF's LINEAR interpolation; at a
// whole frame the keys themselves.
std::vector<Mat4> poses_at(const Track& track, const PartAnimation& parts, double time);

// For each id (0 = background, then the parts, then the scenery) two column-major
// float matrices: a world point seen at `now` to clip space at the previous frame,
// and at the next one (its part carried along, and seen through that frame's camera),
// for the shading pass's vectors.
std::vector<std::array<float, 16>> motion_matrices(const std::vector<Mat4>& previous, const std::vector<Mat4>& now,
                                                   const std::vector<Mat4>& next, const Mat4& view_projection_before,
                                                   const Mat4& view_projection_after);

// A world point in pixels (x right, y up from the bottom-left corner), or false
// behind the camera.
bool raster_point(const Mat4& view_projection, Vec3 world, int width, int height, double& x, double& y);

// Column-major float copies, as GL takes them.
std::array<float, 16> to_float(const Mat4& m);
std::vector<std::array<float, 16>> to_float(const std::vector<Mat4>& m);

// The inverse of rotation then translation: transposed rotation, turned translation.
Mat4 rigid_inverse(const Mat4& m);

}  // namespace shardkit::render
