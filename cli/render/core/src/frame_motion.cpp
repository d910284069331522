#include "frame_motion.h"

#include <algorithm>
#include <cmath>

#include "shardkit/rotation.h"

namespace shardkit::render {
namespace {

// Key i0 and i1 = i0 + 1 (clamped) and the weight of i1.
struct KeySpan {
  std::size_t i0 = 0, i1 = 0;
  double s = 0;
};

KeySpan span(std::size_t keys, double time) {
  const double last = double(keys - 1);
  const double t = std::clamp(time, 0.0, last);
  KeySpan k;
  k.i0 = std::size_t(std::floor(t));
  k.i1 = std::min(k.i0 + 1, keys - 1);
  k.s = t - double(k.i0);
  return k;
}

Vec3 translation_at(const std::vector<Vec3>& keys, double time) {
  const KeySpan k = span(keys.size(), time);
  if (k.s == 0) return keys[k.i0];
  return keys[k.i0] + (keys[k.i1] - keys[k.i0]) * k.s;
}

Quat rotation_at(const std::vector<Quat>& keys, double time) {
  const KeySpan k = span(keys.size(), time);
  return slerp_acos(keys[k.i0], keys[k.i1], k.s);  // s == 0 gives the key itself
}

}  // namespace

std::array<float, 16> to_float(const Mat4& m) {
  std::array<float, 16> f{};
  for (int i = 0; i < 16; ++i) f[i] = float(m[i]);
  return f;
}

std::vector<std::array<float, 16>> to_float(const std::vector<Mat4>& m) {
  std::vector<std::array<float, 16>> f;
  f.reserve(m.size());
  for (const Mat4& x : m) f.push_back(to_float(x));
  return f;
}

std::vector<Mat4> poses_at(const Track& track, const PartAnimation& parts, double time) {
  std::vector<Mat4> out(parts.piece_of_part.size() + parts.scenery_count, identity_mat4());
  for (std::size_t p = 0; p < parts.piece_of_part.size(); ++p) {
    Vec3 t = parts.rest_translation[p];
    Quat q;
    if (parts.piece_of_part[p] >= 0) {
      const PieceTrack& piece = track.pieces[std::size_t(parts.piece_of_part[p])];
      if (!piece.translation.empty()) t = translation_at(piece.translation, time);
      if (!piece.rotation.empty()) q = rotation_at(piece.rotation, time);
    }
    out[p] = rigid_transform(t, q);
  }
  return out;
}

Mat4 rigid_inverse(const Mat4& m) {
  Mat4 r = identity_mat4();
  for (int row = 0; row < 3; ++row)
    for (int col = 0; col < 3; ++col) r[col * 4 + row] = m[row * 4 + col];
  for (int row = 0; row < 3; ++row) r[12 + row] = -(r[row] * m[12] + r[4 + row] * m[13] + r[8 + row] * m[14]);
  return r;
}

std::vector<std::array<float, 16>> motion_matrices(const std::vector<Mat4>& previous, const std::vector<Mat4>& now,
                                                   const std::vector<Mat4>& next, const Mat4& before,
                                                   const Mat4& after) {
  std::vector<std::array<float, 16>> out(2 * (now.size() + 1));
  out[0] = to_float(before), out[1] = to_float(after);  // id 0: background
  for (std::size_t p = 0; p < now.size(); ++p) {
    const Mat4 back_to_rest = rigid_inverse(now[p]);
    out[2 * (p + 1)] = to_float(multiply(before, multiply(previous[p], back_to_rest)));
    out[2 * (p + 1) + 1] = to_float(multiply(after, multiply(next[p], back_to_rest)));
  }
  return out;
}

bool raster_point(const Mat4& m, Vec3 p, int width, int height, double& x, double& y) {
  const double cx = m[0] * p.x + m[4] * p.y + m[8] * p.z + m[12];
  const double cy = m[1] * p.x + m[5] * p.y + m[9] * p.z + m[13];
  const double cw = m[3] * p.x + m[7] * p.y + m[11] * p.z + m[15];
  if (!(cw > 1e-9)) return false;
  x = (cx / cw * 0.5 + 0.5) * width;
  y = (cy / cw * 0.5 + 0.5) * height;
  return true;
}

}  // namespace shardkit::render
