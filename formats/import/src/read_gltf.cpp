// glTF 2.0 and GLB: every node of the default scene (scene 0 when none is marked),
// transforms composed root to leaf and baked into world-space positions; normals by
// the inverse transpose, renormalised; mirroring nodes get their winding flipped so
// outward stays outward. EXT_mesh_gpu_instancing is expanded, one copy per instance.
// Only triangle modes are read; points and lines are skipped with a warning.
// KHR_draco_mesh_compression primitives are decoded by gltf_draco.cpp.
// glTF UVs are already in the Model's convention (v down) and kept as they are.
#include <algorithm>
#include <climits>
#include <iterator>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "gltf_accessor.h"
#include "gltf_draco.h"
#include "gltf_load.h"
#include "gltf_materials.h"
#include "gltf_transform.h"
#include "mesh_builder.h"
#include "readers.h"
#include "shardkit/value_range.h"

namespace shardkit::io::detail {
namespace {

// One primitive's vertex data in its mesh's local space, decoded once however many
// nodes or instances use it.
struct Primitive {
  std::vector<double> positions, normals, uvs;  // 3, 3 and 2 per vertex (or empty)
  std::vector<Tri> triangles;
  std::uint32_t material = 0;
};

// Triangles of a TRIANGLES / TRIANGLE_STRIP / TRIANGLE_FAN index sequence, with the
// orientation rules of the glTF specification (section 3.7.2.1).
std::vector<Tri> triangles_of(int mode, const std::vector<std::uint32_t>& v) {
  std::vector<Tri> out;
  if (mode == TINYGLTF_MODE_TRIANGLES) {
    for (std::size_t i = 0; i + 2 < v.size(); i += 3) out.push_back({v[i], v[i + 1], v[i + 2]});
  } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
    for (std::size_t i = 0; i + 2 < v.size(); ++i) {
      out.push_back(i % 2 == 0 ? Tri{v[i], v[i + 1], v[i + 2]} : Tri{v[i], v[i + 2], v[i + 1]});
    }
  } else {
    for (std::size_t i = 1; i + 1 < v.size(); ++i) out.push_back({v[i], v[i + 1], v[0]});
  }
  return out;
}

bool is_triangle_mode(int mode) {
  return mode == TINYGLTF_MODE_TRIANGLES || mode == TINYGLTF_MODE_TRIANGLE_STRIP ||
         mode == TINYGLTF_MODE_TRIANGLE_FAN;
}

constexpr std::size_t kMaxVertices = std::size_t(1) << 31;
constexpr std::size_t kMaxNodeVisits = 10'000'000;
constexpr const char* kBadWorld = "world transform is degenerate (determinant 0) or has a huge entry";

class GltfReader {
 public:
  GltfReader(const Source& source, bool binary) : source_(source), binary_(binary) {}

  Result<Model> read() {
    if (source_.bytes.size() > UINT_MAX) return file_error(source_, "file too large for glTF");
    std::string error;
    std::vector<std::string> warnings;
    if (!load_gltf(source_.bytes, binary_, source_.base_dir, gltf_, error, warnings)) {
      return file_error(source_, error);
    }
    for (const std::string& w : warnings) warn(w);
    warn_unsupported_required_extensions();
    convert_gltf_materials(gltf_, source_.name, model_);
    if (!read_scene()) return file_error(source_, error_);
    report_skipped();
    if (model_.materials.empty()) add_default_material(model_);
    model_.mesh = builder_.finish();
    return std::move(model_);
  }

 private:
  bool read_scene() {
    std::vector<int> roots;
    if (!gltf_.scenes.empty()) {
      int scene = gltf_.defaultScene >= 0 && std::size_t(gltf_.defaultScene) < gltf_.scenes.size()
                      ? gltf_.defaultScene
                      : 0;
      roots = gltf_.scenes[scene].nodes;
    } else {
      roots = parentless_nodes();
      if (!roots.empty()) warn("no scene; reading every root node");
    }
    if (!gltf_.skins.empty()) warn("skins ignored: skinned meshes are read with their node transforms");
    warn_shared_children();
    on_path_.assign(gltf_.nodes.size(), false);
    for (int root : roots) {
      if (!visit(root, identity_mat4())) return false;
    }
    return true;
  }

  void warn_unsupported_required_extensions() {
    static const char* const known[] = {"KHR_draco_mesh_compression", "EXT_mesh_gpu_instancing",
                                        "KHR_mesh_quantization", "KHR_texture_transform",
                                        "KHR_materials_unlit"};
    for (const std::string& name : gltf_.extensionsRequired) {
      if (std::find(std::begin(known), std::end(known), name) == std::end(known)) {
        warn("requires extension " + name + ", which is not supported; read without it");
      }
    }
  }

  // glTF forbids a node with two parents, but some files (Draco's
  // CubeScaledInstances) use it to instance a subtree; it is drawn under each parent.
  void warn_shared_children() {
    std::vector<int> parents(gltf_.nodes.size(), 0);
    for (const tinygltf::Node& n : gltf_.nodes) {
      for (int c : n.children) {
        if (c >= 0 && std::size_t(c) < parents.size()) ++parents[c];
      }
    }
    for (std::size_t i = 0; i < parents.size(); ++i) {
      if (parents[i] > 1) {
        warn("node " + std::to_string(i) + " has " + std::to_string(parents[i]) +
             " parents (not valid glTF); it is read once under each");
      }
    }
  }

  std::vector<int> parentless_nodes() const {
    std::vector<bool> child(gltf_.nodes.size(), false);
    for (const tinygltf::Node& n : gltf_.nodes) {
      for (int c : n.children) {
        if (c >= 0 && std::size_t(c) < child.size()) child[c] = true;
      }
    }
    std::vector<int> roots;
    for (std::size_t i = 0; i < child.size(); ++i) {
      if (!child[i]) roots.push_back(static_cast<int>(i));
    }
    return roots;
  }

  bool visit(int index, const Mat4& parent) {
    if (index < 0 || std::size_t(index) >= gltf_.nodes.size()) {
      return fail("node " + std::to_string(index) + " does not exist");
    }
    if (on_path_[index]) return fail("node " + std::to_string(index) + " is its own ancestor");
    // Nodes shared by several parents multiply; stop a file that multiplies forever.
    if (++visits_ > kMaxNodeVisits) {
      return fail("more than " + std::to_string(kMaxNodeVisits) + " node instances");
    }
    const tinygltf::Node& node = gltf_.nodes[index];
    const std::string label = node_label(index, node.name);
    if (const char* bad = bad_local_transform(node.matrix, node.translation, node.rotation, node.scale)) {
      return fail(label + ": " + bad + " has a non-finite or huge entry");
    }
    Mat4 world = multiply(parent, local_matrix(node.matrix, node.translation, node.rotation, node.scale));
    if (node.mesh >= 0) {
      // Checked where a mesh uses it: an empty helper node may be scaled to zero.
      if (!usable_world(world)) return fail(label + ": " + kBadWorld);
      std::vector<Mat4> instances;
      if (!instance_matrices(node, instances)) return false;
      for (std::size_t i = 0; i < instances.size(); ++i) {
        const Mat4 placed = multiply(world, instances[i]);
        if (!usable_world(placed)) {
          return fail(label + ": EXT_mesh_gpu_instancing instance " + std::to_string(i) + ": " + kBadWorld);
        }
        if (!emit_mesh(node.mesh, placed, label)) return false;
      }
    }
    on_path_[index] = true;
    for (int child : node.children) {
      if (!visit(child, world)) return false;
    }
    on_path_[index] = false;
    return true;
  }

  // The node's EXT_mesh_gpu_instancing transforms, or the identity alone.
  bool instance_matrices(const tinygltf::Node& node, std::vector<Mat4>& out) {
    auto ext = node.extensions.find("EXT_mesh_gpu_instancing");
    if (ext == node.extensions.end() || !ext->second.Get("attributes").IsObject()) {
      out.push_back(identity_mat4());
      return true;
    }
    const tinygltf::Value& attributes = ext->second.Get("attributes");
    std::vector<double> t, r, s;
    std::size_t count = 0;
    for (auto [name, components, values] : {std::tuple{"TRANSLATION", 3, &t},
                                            std::tuple{"ROTATION", 4, &r},
                                            std::tuple{"SCALE", 3, &s}}) {
      if (!attributes.Has(name)) continue;
      if (!read_accessor(gltf_, attributes.Get(name).GetNumberAsInt(), components, *values, error_))
        return fail("EXT_mesh_gpu_instancing " + std::string(name) + ": " + error_);
      std::size_t n = values->size() / components;
      if (std::size_t bad = first_out_of_range(*values, components, kCoordinateRange); bad < n) {
        return fail("EXT_mesh_gpu_instancing " + std::string(name) + " " + std::to_string(bad) +
                    " has a non-finite or huge entry");
      }
      if (count != 0 && n != count) return fail("EXT_mesh_gpu_instancing attribute counts differ");
      count = n;
    }
    for (std::size_t i = 0; i < count; ++i) {
      Vec3 tv = t.empty() ? Vec3{} : Vec3{t[3 * i], t[3 * i + 1], t[3 * i + 2]};
      std::array<double, 4> q = r.empty() ? std::array<double, 4>{0, 0, 0, 1}
                                          : std::array<double, 4>{r[4 * i], r[4 * i + 1],
                                                                  r[4 * i + 2], r[4 * i + 3]};
      Vec3 sv = s.empty() ? Vec3{1, 1, 1} : Vec3{s[3 * i], s[3 * i + 1], s[3 * i + 2]};
      out.push_back(trs_matrix(tv, q, sv));
    }
    return true;
  }

  bool emit_mesh(int mesh, const Mat4& world, const std::string& node) {
    if (std::size_t(mesh) >= gltf_.meshes.size()) {
      return fail("mesh " + std::to_string(mesh) + " does not exist");
    }
    const auto& primitives = gltf_.meshes[mesh].primitives;
    for (std::size_t p = 0; p < primitives.size(); ++p) {
      if (!is_triangle_mode(primitives[p].mode)) {
        ++skipped_primitives_;
        continue;
      }
      const Primitive* data = decoded(mesh, static_cast<int>(p));
      if (!data) return false;
      if (!emit(*data, world)) {
        return fail(node + ": mesh " + std::to_string(mesh) + " primitive " + std::to_string(p) + ": " + error_);
      }
    }
    return true;
  }

  bool emit(const Primitive& data, const Mat4& world) {
    // Indices are 32-bit; instancing could otherwise multiply past them.
    if (builder_.position_count() + data.positions.size() / 3 > kMaxVertices) {
      return fail("more than " + std::to_string(kMaxVertices) + " vertices after instancing");
    }
    std::uint32_t base = static_cast<std::uint32_t>(builder_.position_count());
    std::size_t nv = data.positions.size() / 3;
    for (std::size_t i = 0; i < nv; ++i) {
      const double* p = &data.positions[3 * i];
      const Vec3 placed = transform_point(world, {p[0], p[1], p[2]});
      // In range locally and still out of it: the node transform made it so.
      if (!in_range(placed, kCoordinateRange)) {
        return fail("POSITION " + std::to_string(i) + std::string(" ") + kCoordinateRange.says +
                    " after the node transform");
      }
      builder_.add_position(placed);
    }
    NormalMatrix normal_matrix(world);
    bool mirror = det3(world) < 0;
    for (const Tri& local : data.triangles) {
      // A mirroring transform turns counter-clockwise into clockwise: swap two corners.
      Tri order = mirror ? Tri{local[0], local[2], local[1]} : local;
      Tri tri{base + order[0], base + order[1], base + order[2]};
      CornerNormals n;
      CornerUvs uv;
      for (int c = 0; c < 3; ++c) {
        std::size_t v = order[c];
        if (!data.normals.empty()) {
          const double* d = &data.normals[3 * v];
          n[c] = normalized(normal_matrix.apply({d[0], d[1], d[2]}));
        }
        if (!data.uvs.empty()) uv[c] = {data.uvs[2 * v], data.uvs[2 * v + 1]};
      }
      builder_.add_triangle(tri, data.material, data.normals.empty() ? nullptr : &n,
                            data.uvs.empty() ? nullptr : &uv);
    }
    return true;
  }

  // The decoded primitive, cached; null after setting error_.
  const Primitive* decoded(int mesh, int p) {
    auto key = std::make_pair(mesh, p);
    auto found = cache_.find(key);
    if (found != cache_.end()) return &found->second;
    Primitive data;
    if (!decode(gltf_.meshes[mesh].primitives[p], data)) {
      error_ = "mesh " + std::to_string(mesh) + " primitive " + std::to_string(p) + ": " + error_;
      return nullptr;
    }
    return &cache_.emplace(key, std::move(data)).first->second;
  }

  bool decode(const tinygltf::Primitive& prim, Primitive& data) {
    if (!prim.targets.empty()) warn("morph targets ignored");
    data.material = material_index(prim.material);
    int uv_set = base_color_texcoord(gltf_, prim.material);
    auto draco = prim.extensions.find("KHR_draco_mesh_compression");
    if (draco != prim.extensions.end()) {
      DracoPrimitive decoded;
      if (!decode_draco_primitive(gltf_, draco->second, uv_set, decoded, error_)) return false;
      data.positions = std::move(decoded.positions);
      data.normals = std::move(decoded.normals);
      data.uvs = std::move(decoded.uvs);
      data.triangles = std::move(decoded.triangles);
      return check_values(data, "TEXCOORD_" + std::to_string(uv_set));
    }
    auto attribute = [&](const std::string& name) {
      auto it = prim.attributes.find(name);
      return it == prim.attributes.end() ? -1 : it->second;
    };
    int position = attribute("POSITION");
    if (position < 0) return fail("no POSITION attribute");
    if (!read_accessor(gltf_, position, 3, data.positions, error_)) return false;
    std::size_t nv = data.positions.size() / 3;
    int normal = attribute("NORMAL");
    if (normal >= 0 && !read_vertex_attribute(normal, 3, nv, data.normals)) return false;
    int uv = attribute("TEXCOORD_" + std::to_string(uv_set));
    if (uv >= 0 && !read_vertex_attribute(uv, 2, nv, data.uvs)) return false;
    return check_values(data, "TEXCOORD_" + std::to_string(uv_set)) &&
           read_triangles(prim, nv, data.triangles);
  }

  // Positions and texture coordinates as the next stages need them (value_range.h).
  bool check_values(const Primitive& data, const std::string& uv_name) {
    if (std::size_t bad = first_out_of_range(data.positions, 3, kCoordinateRange); bad < data.positions.size() / 3) {
      return fail("POSITION " + std::to_string(bad) + " " + kCoordinateRange.says);
    }
    if (std::size_t bad = first_out_of_range(data.uvs, 2, kFloatRange); bad < data.uvs.size() / 2) {
      return fail(uv_name + " " + std::to_string(bad) + " " + kFloatRange.says);
    }
    return true;
  }

  bool read_vertex_attribute(int accessor, int components, std::size_t nv, std::vector<double>& out) {
    if (!read_accessor(gltf_, accessor, components, out, error_)) return false;
    if (out.size() != nv * components) return fail("attribute counts differ from POSITION's");
    return true;
  }

  bool read_triangles(const tinygltf::Primitive& prim, std::size_t nv, std::vector<Tri>& out) {
    std::vector<std::uint32_t> indices;
    if (prim.indices >= 0) {
      if (!read_indices(gltf_, prim.indices, indices, error_)) return false;
      for (std::uint32_t i : indices) {
        if (i >= nv) {
          return fail("index " + std::to_string(i) + " out of range (" + std::to_string(nv) +
                      " vertices)");
        }
      }
    } else {
      indices.resize(nv);
      for (std::size_t i = 0; i < nv; ++i) indices[i] = static_cast<std::uint32_t>(i);
    }
    out = triangles_of(prim.mode, indices);
    return true;
  }

  std::uint32_t material_index(int material) {
    if (material >= 0 && std::size_t(material) < gltf_.materials.size()) {
      return static_cast<std::uint32_t>(material);
    }
    if (default_material_ < 0) default_material_ = static_cast<int>(add_default_material(model_));
    return static_cast<std::uint32_t>(default_material_);
  }

  void report_skipped() {
    if (skipped_primitives_ > 0) {
      warn("skipped " + std::to_string(skipped_primitives_) +
           " primitive(s) that are points or lines, not triangles");
    }
  }

  void warn(const std::string& message) {
    std::string line = source_.name + ": " + message;
    for (const std::string& w : model_.warnings) {
      if (w == line) return;  // once is enough
    }
    model_.warnings.push_back(line);
  }

  bool fail(std::string message) {
    error_ = std::move(message);
    return false;
  }

  const Source& source_;
  bool binary_;
  tinygltf::Model gltf_;
  Model model_;
  MeshBuilder builder_;
  std::map<std::pair<int, int>, Primitive> cache_;
  std::vector<bool> on_path_;
  int default_material_ = -1;
  std::size_t skipped_primitives_ = 0;
  std::size_t visits_ = 0;
  std::string error_;
};

}  // namespace

Result<Model> read_gltf(const Source& source, bool binary) {
  return GltfReader(source, binary).read();
}

}  // namespace shardkit::io::detail
