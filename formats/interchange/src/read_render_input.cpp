// Reads a fracture / simulate output into a RenderInput (rules in read_render_input.h).
// The file is parsed once (gltf_load.h); the parts come from read_parts.cpp's reader
// on that parse, and this file adds what that reader ignores: the "simulate"
// animation, SHARDKIT_particles, cameras and lights. Extensions are read from the JSON
// text, like read_parts.cpp reads extras.
#include "shardkit/guard.h"
#include "shardkit/io/read_render_input.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <filesystem>
#include <map>
#include <new>
#include <optional>
#include <string>
#include <vector>

#include "gltf_accessor.h"
#include "gltf_load.h"
#include "gltf_transform.h"
#include "read_parts_document.h"
#include "shardkit/io/read_file.h"
#include "shardkit/rotation.h"
#include "shardkit/value_range.h"

namespace shardkit::io {
namespace {

using detail::Failure;
using detail::GltfDocument;
using detail::Json;
using detail::member;

// ---------------------------------------------------------------------------------------
// Scene roots: the parts root and camera / light rigs.

int light_of(const GltfDocument& doc, int node) {
  const Json* nodes = member(doc.json, "nodes");
  if (!nodes || !nodes->is_array() || std::size_t(node) >= nodes->size()) return -1;
  const Json* ext = member((*nodes)[node], "extensions");
  const Json* khr = ext ? member(*ext, "KHR_lights_punctual") : nullptr;
  const Json* light = khr ? member(*khr, "light") : nullptr;
  return light && light->is_number_integer() ? light->get<int>() : -1;
}

int scene_of(const tinygltf::Model& gltf) {
  return gltf.defaultScene >= 0 && std::size_t(gltf.defaultScene) < gltf.scenes.size()
             ? gltf.defaultScene
             : 0;
}

// Whether a subtree holds meshes and cameras / lights; `seen` stops a cyclic file.
void survey(const GltfDocument& doc, int node, std::vector<bool>& seen, bool& mesh, bool& rig) {
  if (node < 0 || std::size_t(node) >= doc.gltf.nodes.size() || seen[node]) return;
  seen[node] = true;
  const tinygltf::Node& n = doc.gltf.nodes[node];
  mesh = mesh || n.mesh >= 0;
  rig = rig || n.camera >= 0 || light_of(doc, node) >= 0;
  for (int child : n.children) survey(doc, child, seen, mesh, rig);
}

// The scene's roots without the rigs; empty when there is nothing to drop.
bool parts_root(const GltfDocument& doc, std::optional<int>& root, Failure& failure) {
  if (doc.gltf.scenes.empty()) return true;  // read_parts names the problem
  const std::vector<int>& roots = doc.gltf.scenes[scene_of(doc.gltf)].nodes;
  if (roots.size() <= 1) return true;
  std::vector<int> others;
  for (int r : roots) {
    std::vector<bool> seen(doc.gltf.nodes.size(), false);
    bool mesh = false, rig = false;
    survey(doc, r, seen, mesh, rig);
    if (!rig || mesh) others.push_back(r);
  }
  if (others.size() != 1) {
    return failure.fail("not a Shardkit parts file: the scene has " + std::to_string(others.size()) +
                        " root nodes that are not camera or light rigs, not 1");
  }
  root = others[0];
  return true;
}

// ---------------------------------------------------------------------------------------
// World transforms of cameras and lights.

class RigReader {
 public:
  RigReader(const GltfDocument& doc, RenderInput& out, Failure& failure)
      : doc_(doc), out_(out), failure_(failure), world_(doc.gltf.nodes.size()) {}

  // World matrices of every node reachable from the scene, then cameras and lights in
  // node order (deterministic, independent of the hierarchy).
  bool read() {
    std::vector<bool> seen(doc_.gltf.nodes.size(), false);
    if (!doc_.gltf.scenes.empty()) {
      for (int r : doc_.gltf.scenes[scene_of(doc_.gltf)].nodes) walk(r, identity_mat4(), seen);
    }
    for (std::size_t i = 0; i < world_.size(); ++i) {
      if (!world_[i]) continue;
      if (!camera(int(i)) || !light(int(i))) return false;
    }
    return true;
  }

 private:
  void walk(int node, const Mat4& parent, std::vector<bool>& seen) {
    if (node < 0 || std::size_t(node) >= world_.size() || seen[node]) return;
    seen[node] = true;
    const tinygltf::Node& n = doc_.gltf.nodes[node];
    if (const char* bad = detail::bad_local_transform(n.matrix, n.translation, n.rotation, n.scale)) {
      bad_local_[node] = bad;
    }
    world_[node] = multiply(parent, detail::local_matrix(n.matrix, n.translation, n.rotation, n.scale));
    for (int child : n.children) walk(child, *world_[node], seen);
  }

  static Vec3 position(const Mat4& m) { return {m[12], m[13], m[14]}; }

  // A camera's or light's node transform as the renderer needs it (value_range.h):
  // local entries finite and in range, the world transform invertible and in range.
  bool usable_transform(int node) {
    const std::string label = detail::node_label(node, doc_.gltf.nodes[node].name);
    if (bad_local_[node]) return failure_.fail(label + ": " + bad_local_[node] + " has a non-finite or huge entry");
    if (!detail::usable_world(*world_[node])) {
      return failure_.fail(label + ": world transform is degenerate (determinant 0) or has a huge entry");
    }
    return true;
  }

  bool float_values(const std::string& what, std::initializer_list<double> values) {
    for (double v : values) {
      if (!in_range(v, kFloatRange)) return failure_.fail(what + " " + kFloatRange.says);
    }
    return true;
  }

  bool camera(int node) {
    const tinygltf::Node& n = doc_.gltf.nodes[node];
    if (n.camera < 0) return true;
    if (std::size_t(n.camera) >= doc_.gltf.cameras.size()) {
      return failure_.fail("node '" + n.name + "': camera " + std::to_string(n.camera) + " does not exist");
    }
    const tinygltf::Camera& c = doc_.gltf.cameras[n.camera];
    if (!usable_transform(node) ||
        !float_values("camera " + std::to_string(n.camera) + ": yfov, znear or zfar",
                      {c.perspective.yfov, c.perspective.znear, c.perspective.zfar})) {
      return false;
    }
    if (c.type != "perspective") {
      return failure_.fail("node '" + n.name + "': camera type '" + c.type +
                           "' is not supported (only perspective)");
    }
    SceneCamera cam;
    cam.name = n.name;
    cam.position = position(*world_[node]);
    cam.rotation = rotation_of(*world_[node]);
    cam.yfov = c.perspective.yfov;
    cam.znear = c.perspective.znear;
    cam.zfar = c.perspective.zfar;  // 0 when absent: infinite
    out_.cameras.push_back(cam);
    return true;
  }

  bool light(int node) {
    const int index = light_of(doc_, node);
    if (index < 0) return true;
    const tinygltf::Node& n = doc_.gltf.nodes[node];
    if (std::size_t(index) >= doc_.gltf.lights.size()) {
      return failure_.fail("node '" + n.name + "': light " + std::to_string(index) + " does not exist");
    }
    const tinygltf::Light& l = doc_.gltf.lights[index];
    const std::vector<double> colour = l.color.size() == 3 ? l.color : std::vector<double>{0, 0, 0};
    if (!usable_transform(node) ||
        !float_values("light " + std::to_string(index) + ": colour, intensity, range or cone angle",
                      {colour[0], colour[1], colour[2], l.intensity, l.range, l.spot.innerConeAngle,
                       l.spot.outerConeAngle})) {
      return false;
    }
    SceneLight out;
    if (l.type == "directional") out.kind = SceneLight::Kind::Directional;
    else if (l.type == "point") out.kind = SceneLight::Kind::Point;
    else if (l.type == "spot") out.kind = SceneLight::Kind::Spot;
    else return failure_.fail("light " + std::to_string(index) + ": unknown type '" + l.type + "'");
    out.name = n.name.empty() ? l.name : n.name;
    const Mat4& m = *world_[node];
    out.position = position(m);
    out.direction = normalized(Vec3{-m[8], -m[9], -m[10]});
    if (l.color.size() == 3) out.color = {l.color[0], l.color[1], l.color[2]};
    out.intensity = l.intensity;
    out.range = l.range;
    out.inner_cone = l.spot.innerConeAngle;
    out.outer_cone = l.spot.outerConeAngle;
    out_.lights.push_back(out);
    return true;
  }

  const GltfDocument& doc_;
  RenderInput& out_;
  Failure& failure_;
  std::vector<std::optional<Mat4>> world_;  // empty for nodes outside the scene
  std::vector<const char*> bad_local_ = std::vector<const char*>(world_.size(), nullptr);
};

// ---------------------------------------------------------------------------------------
// The animation, resampled at every frame.

struct Channel {
  std::vector<double> times;   // seconds, as written
  std::vector<double> values;  // 3 or 4 per key
  std::vector<long> frames;    // key frames, once the rate is known
};

struct PieceChannels {
  int node = -1;
  std::optional<Channel> translation, rotation;
};

const tinygltf::Animation* simulate_animation(const tinygltf::Model& gltf) {
  for (const tinygltf::Animation& a : gltf.animations) {
    if (a.name == "simulate") return &a;
  }
  return nullptr;
}

class AnimationReader {
 public:
  AnimationReader(const GltfDocument& doc, const PartsScene& scene, int root, Failure& failure)
      : doc_(doc), gltf_(doc.gltf), scene_(scene), root_(root), failure_(failure) {}

  // Channels of parts into `out`, of camera nodes (scene roots) into `cameras`.
  bool read(const tinygltf::Animation& anim, std::vector<PieceChannels>& out, std::vector<PieceChannels>& cameras) {
    for (std::size_t i = 0; i < anim.channels.size(); ++i) {
      if (!read_channel(i, anim, out, cameras)) return false;
    }
    return true;
  }

 private:
  bool read_channel(std::size_t i, const tinygltf::Animation& anim, std::vector<PieceChannels>& out,
                    std::vector<PieceChannels>& cameras) {
    const tinygltf::AnimationChannel& ch = anim.channels[i];
    const std::string where = "animation 'simulate' channel " + std::to_string(i);
    const bool camera = is_root_camera(ch.target_node);
    if (part_index(ch.target_node) < 0 && !camera) {
      return failure_.fail(where + " targets node " + std::to_string(ch.target_node) +
                           ", which is not a part or a camera at the scene's root");
    }
    const bool is_t = ch.target_path == "translation";
    if (!is_t && ch.target_path != "rotation") {
      return failure_.fail(where + " animates '" + ch.target_path + "' (only translation and rotation are read)");
    }
    if (ch.sampler < 0 || std::size_t(ch.sampler) >= anim.samplers.size()) {
      return failure_.fail(where + ": sampler " + std::to_string(ch.sampler) + " does not exist");
    }
    const tinygltf::AnimationSampler& s = anim.samplers[ch.sampler];
    if (s.interpolation != "LINEAR") {
      return failure_.fail(where + ": interpolation " + s.interpolation + " is not LINEAR");
    }
    Channel c;
    std::string error;
    if (!detail::read_accessor(gltf_, s.input, 1, c.times, error) ||
        !detail::read_accessor(gltf_, s.output, is_t ? 3 : 4, c.values, error)) {
      return failure_.fail(where + ": " + error);
    }
    if (c.times.empty() || c.values.size() != c.times.size() * (is_t ? 3 : 4)) {
      return failure_.fail(where + ": key times and values differ in count");
    }
    if (!in_range_values(c.times, 1, kFloatRange, where + ": key time") ||
        !in_range_values(c.values, is_t ? 3 : 4, is_t ? kCoordinateRange : kFloatRange,
                         where + ": " + ch.target_path)) {
      return false;
    }
    PieceChannels& piece = piece_for(ch.target_node, camera ? cameras : out);
    std::optional<Channel>& slot = is_t ? piece.translation : piece.rotation;
    if (slot) return failure_.fail(where + " animates " + ch.target_path + " of that node a second time");
    slot = std::move(c);
    return true;
  }

  bool in_range_values(const std::vector<double>& values, std::size_t components, const ValueRange& range,
                       const std::string& what) {
    const std::size_t bad = first_out_of_range(values, components, range);
    if (bad == values.size() / components) return true;
    return failure_.fail(what + " " + std::to_string(bad) + " " + range.says);
  }

  // A camera node among the scene's roots (where simulate writes a script's cameras):
  // its local transform is its world one, so its animation is too.
  bool is_root_camera(int node) const {
    if (node < 0 || std::size_t(node) >= gltf_.nodes.size() || gltf_.nodes[node].camera < 0) return false;
    if (gltf_.scenes.empty()) return false;
    const std::vector<int>& roots = gltf_.scenes[scene_of(gltf_)].nodes;
    return std::find(roots.begin(), roots.end(), node) != roots.end();
  }

  // Part i is the parts root's child i.
  int part_index(int node) const {
    if (detail::is_scenery_node(doc_, node)) return -1;  // scenery is never animated
    const std::vector<int>& children = gltf_.nodes[root_].children;
    for (std::size_t i = 0; i < children.size() && i < scene_.parts.size(); ++i) {
      if (children[i] == node) return int(i);
    }
    return -1;
  }

  static PieceChannels& piece_for(int node, std::vector<PieceChannels>& out) {
    for (PieceChannels& p : out) {
      if (p.node == node) return p;
    }
    out.push_back({node, {}, {}});
    return out.back();
  }

  const GltfDocument& doc_;
  const tinygltf::Model& gltf_;
  const PartsScene& scene_;
  int root_;
  Failure& failure_;
};

// 1 / the smallest first gap: frame 1's time when any channel kept frame 1.
double inferred_fps(const std::vector<PieceChannels>& pieces) {
  double gap = 0;
  for (const PieceChannels& p : pieces) {
    for (const std::optional<Channel>* c : {&p.translation, &p.rotation}) {
      if (!*c || (*c)->times.size() < 2) continue;
      const double g = (*c)->times[1] - (*c)->times[0];
      if (g > 0 && (gap == 0 || g < gap)) gap = g;
    }
  }
  if (gap == 0) return 30;  // single keys only: any rate gives frame 0
  const double fps = 1 / gap;
  const double whole = std::round(fps);
  return std::abs(fps - whole) <= 1e-6 * whole ? whole : fps;
}

bool key_frames(Channel& c, double fps, const std::string& node, Failure& failure) {
  for (double t : c.times) {
    const double f = t * fps;
    const double k = std::round(f);
    if (!std::isfinite(f) || k < 0 || k > 1e9 || std::abs(f - k) > 1e-3 + 1e-6 * k) {
      return failure.fail("node '" + node + "': key time " + std::to_string(t) +
                          " is not on a frame at " + std::to_string(fps) + " fps");
    }
    if (!c.frames.empty() && long(k) <= c.frames.back()) {
      return failure.fail("node '" + node + "': key times do not increase by whole frames");
    }
    c.frames.push_back(long(k));
  }
  return true;
}

// The segment of keys around `frame` and how far along it is; the ends hold.
void locate(const Channel& c, long frame, std::size_t& a, std::size_t& b, double& s) {
  const std::vector<long>& f = c.frames;
  if (frame <= f.front()) { a = b = 0; s = 0; return; }
  if (frame >= f.back()) { a = b = f.size() - 1; s = 0; return; }
  b = std::size_t(std::upper_bound(f.begin(), f.end(), frame) - f.begin());
  a = b - 1;
  s = double(frame - f[a]) / double(f[b] - f[a]);
}

Vec3 vec3_at(const Channel& c, std::size_t k) {
  return {c.values[3 * k], c.values[3 * k + 1], c.values[3 * k + 2]};
}

Quat quat_at(const Channel& c, std::size_t k) {
  return {c.values[4 * k], c.values[4 * k + 1], c.values[4 * k + 2], c.values[4 * k + 3]};
}

PieceTrack resample(const PieceChannels& p, const Part& part, int frames) {
  PieceTrack out{part.name, {}, {}};
  for (long i = 0; i < frames; ++i) {
    std::size_t a = 0, b = 0;
    double s = 0;
    if (p.translation) {
      locate(*p.translation, i, a, b, s);
      out.translation.push_back(s == 0 ? vec3_at(*p.translation, a)
                                       : lerp(vec3_at(*p.translation, a), vec3_at(*p.translation, b), s));
    } else {
      out.translation.push_back(part.centre_of_mass);  // the node's rest translation
    }
    if (p.rotation) {
      locate(*p.rotation, i, a, b, s);
      out.rotation.push_back(slerp_acos(quat_at(*p.rotation, a), quat_at(*p.rotation, b), s));
    } else {
      out.rotation.push_back(Quat{});
    }
  }
  return out;
}

// ---------------------------------------------------------------------------------------
// SHARDKIT_particles.

class ParticleReader {
 public:
  ParticleReader(const tinygltf::Model& gltf, Failure& failure) : gltf_(gltf), failure_(failure) {}

  bool read(const Json& ext, Track& track, std::optional<int>& frames) {
    const Json* fps = member(ext, "fps");
    if (!fps || !fps->is_number() || !(fps->get<double>() > 0) || !std::isfinite(fps->get<double>())) {
      return failure_.fail("SHARDKIT_particles.fps is not a positive number");
    }
    track.fps = fps->get<double>();
    const Json* groups = member(ext, "groups");
    if (!groups || !groups->is_array()) return failure_.fail("SHARDKIT_particles.groups is not an array");
    for (std::size_t g = 0; g < groups->size(); ++g) {
      ParticleTrack group;
      if (!read_group((*groups)[g], g, group)) return false;
      if (frames && int(group.frames.size()) != *frames) {
        return failure_.fail("SHARDKIT_particles group '" + group.group + "' has " +
                             std::to_string(group.frames.size()) + " frames, not " + std::to_string(*frames));
      }
      frames = int(group.frames.size());
      track.groups.push_back(std::move(group));
    }
    return true;
  }

 private:
  bool read_group(const Json& g, std::size_t index, ParticleTrack& out) {
    const Json* name = member(g, "name");
    const Json* counts = member(g, "frame_counts");
    where_ = "SHARDKIT_particles group " + std::to_string(index);
    if (!name || !name->is_string()) return failure_.fail(where_ + " has no name");
    out.group = name->get<std::string>();
    where_ = "SHARDKIT_particles group '" + out.group + "'";
    if (!counts || !counts->is_array() || counts->size() > 100000000) {
      return failure_.fail(where_ + ": frame_counts is not an array");
    }
    std::size_t total = 0;
    for (const Json& c : *counts) {
      if (!c.is_number_unsigned() || c.get<std::uint64_t>() > 0xFFFFFFFFu) {
        return failure_.fail(where_ + ": frame_counts holds something that is not a count");
      }
      total += c.get<std::size_t>();
    }
    out.frames.resize(counts->size());
    if (total == 0) return true;  // no attributes needed
    const Json* attributes = member(g, "attributes");
    if (!attributes || !attributes->is_object()) return failure_.fail(where_ + " has particles but no attributes");
    Arrays arrays;
    if (!read_arrays(*attributes, total, arrays)) return false;
    split_frames(*counts, arrays, out);
    return true;
  }

  struct Arrays {
    std::vector<double> position, velocity, color, size, alpha, age, id;
    int id_words = 1;
  };

  bool attribute(const Json& attributes, const char* key, int components, std::size_t count,
                 std::vector<double>& out) {
    const Json* a = member(attributes, key);
    if (!a || !a->is_number_integer()) return failure_.fail(where_ + " has no attributes." + key);
    std::string error;
    if (!detail::read_accessor(gltf_, a->get<int>(), components, out, error)) {
      return failure_.fail(where_ + " attributes." + key + ": " + error);
    }
    if (out.size() != count * std::size_t(components)) {
      return failure_.fail(where_ + " attributes." + key + " has " + std::to_string(out.size() / components) +
                           " elements, frame_counts add up to " + std::to_string(count));
    }
    // Positions are coordinates, the rest floats as written (value_range.h).
    const ValueRange& range = std::string_view(key) == "position" ? kCoordinateRange : kFloatRange;
    const std::size_t bad = first_out_of_range(out, std::size_t(components), range);
    if (bad < count) {
      return failure_.fail(where_ + " attributes." + key + " " + std::to_string(bad) + " " + range.says);
    }
    return true;
  }

  bool read_arrays(const Json& attributes, std::size_t n, Arrays& a) {
    const Json* id = member(attributes, "id");
    if (id && id->is_number_integer() && id->get<int>() >= 0 &&
        std::size_t(id->get<int>()) < gltf_.accessors.size() &&
        gltf_.accessors[id->get<int>()].type == TINYGLTF_TYPE_VEC2) {
      a.id_words = 2;
    }
    return attribute(attributes, "position", 3, n, a.position) &&
           attribute(attributes, "velocity", 3, n, a.velocity) &&
           attribute(attributes, "color", 3, n, a.color) && attribute(attributes, "size", 1, n, a.size) &&
           attribute(attributes, "alpha", 1, n, a.alpha) && attribute(attributes, "age", 1, n, a.age) &&
           attribute(attributes, "id", a.id_words, n, a.id);
  }

  static void split_frames(const Json& counts, const Arrays& a, ParticleTrack& out) {
    std::size_t at = 0;
    for (std::size_t f = 0; f < counts.size(); ++f) {
      ParticleSnapshot& s = out.frames[f];
      for (std::size_t end = at + counts[f].get<std::size_t>(); at < end; ++at) {
        std::uint64_t id = static_cast<std::uint64_t>(a.id[at * a.id_words]);
        if (a.id_words == 2) id |= static_cast<std::uint64_t>(a.id[at * 2 + 1]) << 32;
        s.id.push_back(id);
        s.position.push_back({a.position[3 * at], a.position[3 * at + 1], a.position[3 * at + 2]});
        s.velocity.push_back({a.velocity[3 * at], a.velocity[3 * at + 1], a.velocity[3 * at + 2]});
        s.color.push_back({a.color[3 * at], a.color[3 * at + 1], a.color[3 * at + 2]});
        s.size.push_back(a.size[at]);
        s.alpha.push_back(a.alpha[at]);
        s.age.push_back(a.age[at]);
      }
    }
  }

  const tinygltf::Model& gltf_;
  Failure& failure_;
  std::string where_;
};

// ---------------------------------------------------------------------------------------
// The track: particles first (they carry fps and the frame count), then the pieces.

int root_of(const tinygltf::Model& gltf, const std::optional<int>& chosen) {
  if (chosen) return *chosen;
  return gltf.scenes[scene_of(gltf)].nodes[0];  // read_parts checked there is one
}

// A camera node's channels at every frame; a missing one holds the node's own value.
void resample_camera(const PieceChannels& p, const tinygltf::Node& node, int frames, SceneCamera& out) {
  const Vec3 rest_t = node.translation.size() == 3 ? Vec3{node.translation[0], node.translation[1], node.translation[2]}
                                                   : Vec3{};
  const Quat rest_r = node.rotation.size() == 4
                          ? Quat{node.rotation[0], node.rotation[1], node.rotation[2], node.rotation[3]}
                          : Quat{};
  for (long i = 0; i < frames; ++i) {
    std::size_t a = 0, b = 0;
    double s = 0;
    Vec3 t = rest_t;
    Quat r = rest_r;
    if (p.translation) {
      locate(*p.translation, i, a, b, s);
      t = s == 0 ? vec3_at(*p.translation, a) : lerp(vec3_at(*p.translation, a), vec3_at(*p.translation, b), s);
    }
    if (p.rotation) {
      locate(*p.rotation, i, a, b, s);
      r = normalized(slerp_acos(quat_at(*p.rotation, a), quat_at(*p.rotation, b), s));
    }
    out.track_position.push_back(t);
    out.track_rotation.push_back(r);
  }
}

bool read_track(const GltfDocument& doc, const PartsScene& scene, int root, Track& track,
                std::vector<PieceChannels>& cameras, Failure& failure) {
  std::optional<int> frames;
  const Json* ext = member(doc.json, "extensions");
  const Json* particles = ext ? member(*ext, "SHARDKIT_particles") : nullptr;
  if (particles && !ParticleReader(doc.gltf, failure).read(*particles, track, frames)) return false;
  std::vector<PieceChannels> pieces;
  if (const tinygltf::Animation* anim = simulate_animation(doc.gltf)) {
    if (!AnimationReader(doc, scene, root, failure).read(*anim, pieces, cameras)) return false;
  }
  std::vector<PieceChannels> all = pieces;
  all.insert(all.end(), cameras.begin(), cameras.end());
  if (!particles && !all.empty()) track.fps = inferred_fps(all);
  long last = -1;
  for (std::vector<PieceChannels>* list : {&pieces, &cameras}) {
    for (PieceChannels& p : *list) {
      const std::string& name = doc.gltf.nodes[p.node].name;
      for (std::optional<Channel>* c : {&p.translation, &p.rotation}) {
        if (!*c) continue;
        if (!key_frames(**c, track.fps, name, failure)) return false;
        last = std::max(last, (*c)->frames.back());
      }
    }
  }
  if (frames && last >= *frames) {
    return failure.fail("animation 'simulate' has keys at frame " + std::to_string(last) +
                        ", past the particles' " + std::to_string(*frames) + " frames");
  }
  track.frames = frames ? *frames : int(last + 1);
  const std::vector<int>& children = doc.gltf.nodes[root].children;
  for (const PieceChannels& p : pieces) {
    const std::size_t part = std::size_t(std::find(children.begin(), children.end(), p.node) - children.begin());
    track.pieces.push_back(resample(p, scene.parts[part], track.frames));
  }
  return true;
}

Result<RenderInput> read_checked(const std::vector<std::uint8_t>& bytes, const std::string& name,
                                 const std::string& base_dir) {
  GltfDocument doc;
  std::string error;
  if (!detail::load_document(bytes, base_dir, doc, error)) return input_error(name + ": " + error);
  Failure failure;
  std::optional<int> root;
  RenderInput out;
  std::vector<PieceChannels> cameras;
  if (!parts_root(doc, root, failure) || !detail::read_parts_document(doc, root, out.scene, failure) ||
      !read_track(doc, out.scene, root_of(doc.gltf, root), out.track, cameras, failure) ||
      !RigReader(doc, out, failure).read()) {
    return input_error(name + ": " + failure.message);
  }
  // RigReader gave the cameras in node order, and a node has at most one camera.
  for (const PieceChannels& c : cameras) {
    std::size_t k = 0;
    for (std::size_t node = 0; node < std::size_t(c.node); ++node) k += doc.gltf.nodes[node].camera >= 0;
    if (k < out.cameras.size()) resample_camera(c, doc.gltf.nodes[c.node], std::max(out.track.frames, 1), out.cameras[k]);
  }
  return out;
}

}  // namespace

Result<RenderInput> read_render_input_bytes(const std::vector<std::uint8_t>& bytes, const std::string& display_name,
                                           const std::string& base_dir) {
  return guard(display_name, "reading the render input", [&] { return read_checked(bytes, display_name, base_dir); });
}

Result<RenderInput> read_render_input(const std::string& path) {
  return read_path_with(path, [](const auto& bytes, const std::string& name, const std::string& dir) {
    return read_render_input_bytes(bytes, name, dir);
  });
}

}  // namespace shardkit::io
