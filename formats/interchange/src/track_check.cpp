#include "track_check.h"

#include <cmath>
#include <string>
#include <vector>

namespace shardkit::io::detail {
namespace {

bool finite(const Quat& q) {
  return std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z) && std::isfinite(q.w);
}

template <class T, class Finite>
bool all_finite(const std::vector<T>& values, Finite is_ok) {
  for (const T& v : values) {
    if (!is_ok(v)) return false;
  }
  return true;
}

Status check_piece(const PieceTrack& piece, std::size_t frames) {
  const std::string what = "track piece '" + piece.node + "'";
  if (piece.translation.size() != frames || piece.rotation.size() != frames) {
    return internal_error(what + " has " + std::to_string(piece.translation.size()) +
                          " translations and " + std::to_string(piece.rotation.size()) +
                          " rotations for " + std::to_string(frames) + " frames");
  }
  if (!all_finite(piece.translation, [](const Vec3& v) { return is_finite(v); }) ||
      !all_finite(piece.rotation, [](const Quat& q) { return finite(q); })) {
    return internal_error(what + " has a value that is not finite");
  }
  return {};
}

Status check_snapshot(const ParticleSnapshot& s, const std::string& what) {
  const std::size_t n = s.id.size();
  for (std::size_t size : {s.position.size(), s.velocity.size(), s.color.size(), s.age.size(),
                           s.size.size(), s.alpha.size()}) {
    if (size != n) return internal_error(what + ": attribute arrays differ in length from id's");
  }
  const auto vec_ok = [](const Vec3& v) { return is_finite(v); };
  const auto num_ok = [](double v) { return std::isfinite(v); };
  if (!all_finite(s.position, vec_ok) || !all_finite(s.velocity, vec_ok) ||
      !all_finite(s.color, vec_ok) || !all_finite(s.age, num_ok) || !all_finite(s.size, num_ok) ||
      !all_finite(s.alpha, num_ok)) {
    return internal_error(what + " has a value that is not finite");
  }
  return {};
}

Status check_group(const ParticleTrack& group, std::size_t frames) {
  const std::string what = "particle group '" + group.group + "'";
  if (group.frames.size() != frames) {
    return internal_error(what + " has " + std::to_string(group.frames.size()) +
                          " snapshots for " + std::to_string(frames) + " frames");
  }
  for (std::size_t f = 0; f < frames; ++f) {
    if (Status s = check_snapshot(group.frames[f], what + " frame " + std::to_string(f)); !s) {
      return s;
    }
  }
  return {};
}

}  // namespace

Status check_track(const Track& track) {
  if (!std::isfinite(track.fps) || !(track.fps > 0)) {
    return internal_error("track fps is not a positive finite number");
  }
  if (track.frames < 0) return internal_error("track has a negative frame count");
  const auto frames = static_cast<std::size_t>(track.frames);
  for (const PieceTrack& piece : track.pieces) {
    if (Status s = check_piece(piece, frames); !s) return s;
  }
  for (const ParticleTrack& group : track.groups) {
    if (Status s = check_group(group, frames); !s) return s;
  }
  return {};
}

}  // namespace shardkit::io::detail
