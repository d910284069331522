// The animation and particle parts of simulate's glTF output (docs/simulate.md,
// "Output layout"), added to the parts document that write_gltf.cpp builds.
//
// Frame i is at time i / fps. Each channel keeps its own subset of the frames (see
// AnimationOptions::key_tolerance), and channels whose subsets are equal share one
// time accessor. Everything is appended to the buffer in track order, so equal inputs
// give equal bytes.
#include "shardkit/io/write_animation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "gltf_writer_core.h"
#include "shardkit/guard.h"
#include "shardkit/rotation.h"
#include "track_check.h"

namespace shardkit::io {
namespace {

using detail::Accessors;
using detail::BinaryBuffer;
using detail::Json;
using detail::kFloat;
using detail::kUnsignedInt;

constexpr const char* kParticlesExtension = "SHARDKIT_particles";

// ---------------------------------------------------------------------------------------
// Rotations (the quaternion math is shardkit/rotation.h's).

// Unit length, and each on the same side as the one before (dot >= 0), so that a
// player that interpolates componentwise or without the shortest-arc rule still
// turns the short way.
Result<std::vector<Quat>> prepared_rotations(const PieceTrack& piece) {
  std::vector<Quat> out;
  out.reserve(piece.rotation.size());
  for (const Quat& q : piece.rotation) {
    const double n = norm(q);
    if (!(n > 0) || !std::isfinite(n)) {
      return internal_error("track piece '" + piece.node + "' has a zero rotation quaternion");
    }
    Quat u = q * (1 / n);
    if (!out.empty() && dot(out.back(), u) < 0) u = -u;
    out.push_back(u);
  }
  return out;
}

// ---------------------------------------------------------------------------------------
// Key reduction.

// From the last kept key a, the next key is the farthest b such that every frame
// strictly between a and b is within `tolerance` of the interpolation between a and b.
// b is found by doubling the span, then bisecting, so a piece at rest costs
// O(n log n) checks instead of O(n^2). Where the error does not grow with the span,
// this may keep a key more than needed, never one less. First and last always stay.
template <class Deviation>
std::vector<std::uint32_t> reduce_keys(std::size_t n, double tolerance, Deviation deviation) {
  std::vector<std::uint32_t> keys;
  if (n == 0) return keys;
  if (!(tolerance > 0)) {
    for (std::size_t i = 0; i < n; ++i) keys.push_back(static_cast<std::uint32_t>(i));
    return keys;
  }
  const auto fits = [&](std::size_t a, std::size_t b) {
    for (std::size_t i = a + 1; i < b; ++i) {
      const double s = double(i - a) / double(b - a);
      if (!(deviation(a, b, i, s) <= tolerance)) return false;
    }
    return true;
  };
  const std::size_t last = n - 1;
  keys.push_back(0);
  for (std::size_t a = 0; a < last;) {
    std::size_t good = a + 1, bad = a + 2;  // a span of one frame always fits
    while (bad <= last && fits(a, bad)) {
      good = bad;
      bad = a + 2 * (bad - a);
    }
    bad = std::min(bad, last + 1);
    while (bad - good > 1) {
      const std::size_t mid = good + (bad - good) / 2;
      (fits(a, mid) ? good : bad) = mid;
    }
    keys.push_back(static_cast<std::uint32_t>(good));
    a = good;
  }
  return keys;
}

std::vector<std::uint32_t> translation_keys(const std::vector<Vec3>& t, double tolerance) {
  return reduce_keys(t.size(), tolerance, [&](std::size_t a, std::size_t b, std::size_t i, double s) {
    return length(lerp(t[a], t[b], s) - t[i]);
  });
}

// A key may go only if both slerp (the glTF rule) and nlerp give it back within the
// tolerance, so the animation looks the same in every player.
std::vector<std::uint32_t> rotation_keys(const std::vector<Quat>& q, double tolerance) {
  return reduce_keys(q.size(), tolerance, [&](std::size_t a, std::size_t b, std::size_t i, double s) {
    return std::max(rotation_angle(slerp_atan2(q[a], q[b], s), q[i]), rotation_angle(nlerp(q[a], q[b], s), q[i]));
  });
}

// ---------------------------------------------------------------------------------------
// Floats.

bool fits_float(double v) {
  return std::isfinite(v) && std::abs(v) <= double(std::numeric_limits<float>::max());
}

// Appends v as floats; false when one does not fit a float.
bool push_floats(std::vector<float>& out, std::initializer_list<double> v) {
  for (double d : v) {
    if (!fits_float(d)) return false;
    out.push_back(static_cast<float>(d));
  }
  return true;
}

int add_float_accessor(const std::vector<float>& values, std::size_t count, const char* type,
                       BinaryBuffer& buffer, Accessors& accessors) {
  return accessors.add(buffer.add_view(values, 0), kFloat, count, type);
}

// ---------------------------------------------------------------------------------------
// The animation.

class AnimationBuilder {
 public:
  AnimationBuilder(const PartsScene& scene, const Track& track, BinaryBuffer& buffer,
                   Accessors& accessors)
      : scene_(scene), track_(track), buffer_(buffer), accessors_(accessors) {}

  Status build(double tolerance, Json& gltf) {
    if (track_.frames == 0 || (track_.pieces.empty() && track_.cameras.empty())) return {};
    if (Status s = make_frame_times(); !s) return s;
    std::map<std::string, int> used;  // node name -> index into track.pieces
    for (const PieceTrack& piece : track_.pieces) {
      Result<int> node = node_of(piece.node, used);
      if (!node) return node.error();
      if (Status s = add_piece(piece, *node, tolerance); !s) return s;
    }
    for (const CameraTrack& camera : track_.cameras)
      if (Status s = add_camera(camera, tolerance, gltf); !s) return s;
    if (channels_.empty()) return {};
    gltf["animations"] = Json::array({Json{{"name", "simulate"},
                                           {"channels", std::move(channels_)},
                                           {"samplers", std::move(samplers_)}}});
    return {};
  }

 private:
  // Float times must still increase strictly, or the validator rejects the input.
  Status make_frame_times() {
    for (int i = 0; i < track_.frames; ++i) {
      const auto t = static_cast<float>(double(i) / track_.fps);
      if (!times_.empty() && !(t > times_.back())) {
        return internal_error("frame " + std::to_string(i) + "'s time does not fit a float " +
                              "apart from the previous frame's");
      }
      times_.push_back(t);
    }
    return {};
  }

  // Part i is node 1 + i (the writer's layout). A name two parts share, or two pieces
  // for one node, would make the target ambiguous or duplicated.
  Result<int> node_of(const std::string& name, std::map<std::string, int>& used) const {
    int found = -1;
    for (std::size_t i = 0; i < scene_.parts.size(); ++i) {
      if (scene_.parts[i].name != name) continue;
      if (found >= 0) return internal_error("track piece '" + name + "': two parts have that name");
      found = static_cast<int>(i) + 1;
    }
    if (found < 0) return internal_error("track piece '" + name + "' names no part");
    if (!used.emplace(name, found).second) {
      return internal_error("track has two pieces for part '" + name + "'");
    }
    return found;
  }

  Status add_piece(const PieceTrack& piece, int node, double tolerance) {
    Result<std::vector<Quat>> rotations = prepared_rotations(piece);
    if (!rotations) return rotations.error();
    std::vector<float> t_out, r_out;
    const std::vector<std::uint32_t> t_keys = translation_keys(piece.translation, tolerance);
    for (std::uint32_t k : t_keys) {
      const Vec3& v = piece.translation[k];
      if (!push_floats(t_out, {v.x, v.y, v.z})) {
        return internal_error("track piece '" + piece.node + "': translation does not fit a float");
      }
    }
    const std::vector<std::uint32_t> r_keys = rotation_keys(*rotations, tolerance);
    for (std::uint32_t k : r_keys) {
      const Quat& q = (*rotations)[k];
      push_floats(r_out, {q.x, q.y, q.z, q.w});  // unit length: always fits
    }
    add_channel(node, "translation", t_keys, t_out, "VEC3");
    add_channel(node, "rotation", r_keys, r_out, "VEC4");
    return {};
  }

  // A script's camera: a glTF perspective camera on a node of its own, a second scene
  // root (a camera rig), posed at frame 0 and animated like a piece when it moves.
  Status add_camera(const CameraTrack& camera, double tolerance, Json& gltf) {
    if (camera.position.empty() || camera.position.size() != camera.rotation.size())
      return internal_error("camera '" + camera.name + "': its track has no frames or mismatched keys");
    if (!fits_float(camera.yfov) || !fits_float(camera.znear) || !fits_float(camera.zfar))
      return internal_error("camera '" + camera.name + "': its lens does not fit a float");
    // One key at a time: Json keeps its keys in order (a vector), so adding one moves
    // the others, and a reference into it would dangle.
    if (!gltf.contains("cameras")) gltf["cameras"] = Json::array();
    gltf["cameras"].push_back(Json{{"name", camera.name},
                                   {"type", "perspective"},
                                   {"perspective", Json{{"yfov", camera.yfov}, {"znear", camera.znear}, {"zfar", camera.zfar}}}});
    const std::size_t camera_index = gltf["cameras"].size() - 1;
    const Vec3 p = camera.position[0];
    const Quat q = camera.rotation[0];
    std::vector<float> t, r;
    if (!push_floats(t, {p.x, p.y, p.z})) return internal_error("camera '" + camera.name + "': position does not fit a float");
    push_floats(r, {q.x, q.y, q.z, q.w});
    // After the root, the parts and the scenery (write_gltf.cpp splices these in last).
    if (!gltf.contains("nodes")) gltf["nodes"] = Json::array();
    const int node = 1 + int(scene_.parts.size()) + int(scene_.scenery.size()) + int(gltf["nodes"].size());
    gltf["nodes"].push_back(Json{{"name", camera.name},
                                 {"camera", camera_index},
                                 {"translation", Json::array({t[0], t[1], t[2]})},
                                 {"rotation", Json::array({r[0], r[1], r[2], r[3]})}});
    gltf["scenes"][0]["nodes"].push_back(node);
    bool moves = false;
    for (std::size_t i = 1; i < camera.position.size(); ++i)
      moves = moves || camera.position[i] != p || !(camera.rotation[i] == q);
    if (!moves) return {};
    return add_piece(PieceTrack{camera.name, camera.position, camera.rotation}, node, tolerance);
  }

  void add_channel(int node, const char* path, const std::vector<std::uint32_t>& keys,
                   const std::vector<float>& values, const char* type) {
    const int input = time_accessor(keys);
    const int output = add_float_accessor(values, keys.size(), type, buffer_, accessors_);
    channels_.push_back(
        Json{{"sampler", samplers_.size()}, {"target", Json{{"node", node}, {"path", path}}}});
    samplers_.push_back(Json{{"input", input}, {"interpolation", "LINEAR"}, {"output", output}});
  }

  // One accessor per distinct key set; the spec requires min and max on inputs.
  int time_accessor(const std::vector<std::uint32_t>& keys) {
    auto known = time_accessors_.find(keys);
    if (known != time_accessors_.end()) return known->second;
    std::vector<float> t;
    for (std::uint32_t k : keys) t.push_back(times_[k]);
    const double bounds[2] = {static_cast<double>(t.front()), static_cast<double>(t.back())};
    const int a = accessors_.add(buffer_.add_view(t, 0), kFloat, t.size(), "SCALAR", bounds, 1);
    time_accessors_.emplace(keys, a);
    return a;
  }

  const PartsScene& scene_;
  const Track& track_;
  BinaryBuffer& buffer_;
  Accessors& accessors_;
  std::vector<float> times_;  // every frame's time, as written
  std::map<std::vector<std::uint32_t>, int> time_accessors_;
  Json channels_ = Json::array(), samplers_ = Json::array();
};

// ---------------------------------------------------------------------------------------
// Particles: per group, one accessor per attribute holding every frame's particles in
// frame order; frame_counts says how many belong to each frame.

struct GroupArrays {
  std::vector<float> position, velocity, color, size, alpha, age;
  std::vector<std::uint32_t> id;  // one or two words per particle
  std::size_t count = 0;
  bool wide_ids = false;          // some id needs more than 32 bits
};

Result<GroupArrays> group_arrays(const ParticleTrack& group) {
  GroupArrays g;
  for (const ParticleSnapshot& s : group.frames) {
    for (std::uint64_t id : s.id) g.wide_ids = g.wide_ids || id > 0xFFFFFFFFu;
  }
  for (const ParticleSnapshot& s : group.frames) {
    for (std::size_t i = 0; i < s.id.size(); ++i) {
      const Vec3 p = s.position[i], v = s.velocity[i], c = s.color[i];
      if (!push_floats(g.position, {p.x, p.y, p.z}) || !push_floats(g.velocity, {v.x, v.y, v.z}) ||
          !push_floats(g.color, {c.x, c.y, c.z}) || !push_floats(g.size, {s.size[i]}) ||
          !push_floats(g.alpha, {s.alpha[i]}) || !push_floats(g.age, {s.age[i]})) {
        return internal_error("particle group '" + group.group + "': a value does not fit a float");
      }
      g.id.push_back(static_cast<std::uint32_t>(s.id[i]));
      if (g.wide_ids) g.id.push_back(static_cast<std::uint32_t>(s.id[i] >> 32));
    }
    g.count += s.id.size();
  }
  return g;
}

Json group_attributes(const GroupArrays& g, BinaryBuffer& buffer, Accessors& accessors) {
  const auto add = [&](const std::vector<float>& v, const char* type) {
    return add_float_accessor(v, g.count, type, buffer, accessors);
  };
  Json a = Json::object();
  a["position"] = add(g.position, "VEC3");
  a["velocity"] = add(g.velocity, "VEC3");
  a["color"] = add(g.color, "VEC3");
  a["size"] = add(g.size, "SCALAR");
  a["alpha"] = add(g.alpha, "SCALAR");
  a["age"] = add(g.age, "SCALAR");
  a["id"] = accessors.add(buffer.add_view(g.id, 0), kUnsignedInt, g.count,
                          g.wide_ids ? "VEC2" : "SCALAR");
  return a;
}

Status add_particles(const Track& track, BinaryBuffer& buffer, Accessors& accessors, Json& gltf) {
  if (track.groups.empty()) return {};
  Json groups = Json::array();
  for (const ParticleTrack& group : track.groups) {
    Result<GroupArrays> arrays = group_arrays(group);
    if (!arrays) return arrays.error();
    Json counts = Json::array();
    for (const ParticleSnapshot& s : group.frames) counts.push_back(s.id.size());
    Json g{{"name", group.group}, {"frame_counts", std::move(counts)}};
    // An accessor needs count >= 1: a group that never has a particle has none.
    if (arrays->count > 0) g["attributes"] = group_attributes(*arrays, buffer, accessors);
    groups.push_back(std::move(g));
  }
  gltf["extensionsUsed"] = Json::array({kParticlesExtension});
  gltf["extensions"] = Json{
      {kParticlesExtension, Json{{"fps", track.fps}, {"groups", std::move(groups)}}}};
  return {};
}

Result<BytePieces> encode(const PartsScene& scene, const Track& track, const AnimationOptions& options,
                          GltfContainer container) {
  if (Status s = detail::check_track(track); !s) return s.error();
  if (!std::isfinite(options.key_tolerance)) return internal_error("key tolerance is not finite");
  const auto extend = [&](Json& gltf, BinaryBuffer& buffer, Accessors& accessors) -> Status {
    AnimationBuilder animation(scene, track, buffer, accessors);
    if (Status s = animation.build(options.key_tolerance, gltf); !s) return s;
    return add_particles(track, buffer, accessors, gltf);
  };
  return detail::encode_document(scene, container, "simulate", extend);
}

}  // namespace

Result<std::vector<std::uint8_t>> encode_animated_scene(const PartsScene& scene, const Track& track,
                                                        const AnimationOptions& options,
                                                        GltfContainer container) {
  return guard("", "encoding glTF", [&] { return detail::joined(encode(scene, track, options, container)); });
}

Status write_animated_scene(const PartsScene& scene, const Track& track, const AnimationOptions& options,
                            const std::string& path, OutputSet& outputs) {
  return guard(path, "writing", [&] {
    const GltfContainer container = detail::container_for_path(path);
    return detail::write_encoded(
        path, guard("", "encoding glTF", [&] { return encode(scene, track, options, container); }), outputs);
  });
}

Status write_animated_scene(const PartsScene& scene, const Track& track,
                            const AnimationOptions& options, const std::string& path) {
  return write_alone([&](OutputSet& outputs) { return write_animated_scene(scene, track, options, path, outputs); });
}

}  // namespace shardkit::io
