// Reads the parts layout of docs/fracture.md ("Output contract") back into a
// PartsScene. tinygltf parses the file and decodes the meshes, materials and images;
// the extras are read from the JSON text with nlohmann (glb_json.h), which gives
// shortest-form numbers back as the same doubles. The checks turn a file that is not ours into one
// message naming what is missing.
#include "shardkit/io/read_parts.h"

#include <algorithm>
#include <array>
#include <bit>
#include <climits>
#include <exception>
#include <filesystem>
#include <map>
#include <new>
#include <optional>
#include <string>
#include <vector>

#include "gltf_accessor.h"
#include "gltf_load.h"
#include "image_bytes.h"
#include "shardkit/guard.h"
#include "read_parts_document.h"
#include "shardkit/io/read_file.h"
#include "shardkit/value_range.h"

namespace shardkit::io {
namespace {

using detail::Failure;
using detail::Json;
using detail::member;

std::string not_ours(const std::string& what) { return "not a Shardkit parts file: " + what; }

// ---------------------------------------------------------------------------------------
// Extras values, from the document's JSON (see glb_json.h for why not tinygltf's).

bool numbers(const Json& array, std::size_t n, double* out) {
  if (!array.is_array() || array.size() != n) return false;
  for (std::size_t i = 0; i < n; ++i) {
    if (!array[i].is_number()) return false;
    out[i] = array[i].get<double>();
  }
  return true;
}

class NodeExtras {
 public:
  NodeExtras(const Json& extras, const std::string& node, Failure& failure)
      : extras_(extras), node_(node), failure_(failure) {}

  bool number(const char* key, double& out) {
    const Json* v = present(key);
    if (!v) return false;
    if (!v->is_number()) return wrong(key, "a number");
    out = v->get<double>();
    return true;
  }

  bool vec3(const char* key, Vec3& out) {
    double v[3];
    const Json* j = present(key);
    if (!j) return false;
    if (!numbers(*j, 3, v)) return wrong(key, "an array of 3 numbers");
    out = {v[0], v[1], v[2]};
    return true;
  }

  bool array9(const char* key, std::array<double, 9>& out) {
    const Json* j = present(key);
    if (!j) return false;
    if (!numbers(*j, 9, out.data())) return wrong(key, "an array of 9 numbers");
    return true;
  }

  bool planes(const char* key, std::vector<std::array<double, 4>>& out) {
    const Json* list = present(key);
    if (!list) return false;
    if (!list->is_array()) return wrong(key, "an array of [a, b, c, d] planes");
    out.resize(list->size());
    for (std::size_t i = 0; i < out.size(); ++i) {
      if (!numbers((*list)[i], 4, out[i].data())) return wrong(key, "an array of [a, b, c, d] planes");
    }
    return true;
  }

  // Optional (files from before neighbours were written have none); each entry
  // {"part": k, "area": A} names another part of the same scene.
  bool neighbours(const char* key, std::size_t parts, std::vector<Part::Neighbour>& out) {
    const Json* list = member(extras_, key);
    if (!list) return true;
    const std::string expected = "an array of {\"part\": index, \"area\": number} below " + std::to_string(parts);
    if (!list->is_array()) return wrong(key, expected);
    for (const Json& entry : *list) {
      const Json* part = entry.is_object() ? member(entry, "part") : nullptr;
      const Json* area = entry.is_object() ? member(entry, "area") : nullptr;
      if (!part || !area || !part->is_number_integer() || !area->is_number() || part->get<std::int64_t>() < 0 ||
          part->get<std::int64_t>() >= static_cast<std::int64_t>(parts) || !in_range(area->get<double>(), kDerivedRange))
        return wrong(key, expected);
      out.push_back({part->get<int>(), area->get<double>()});
    }
    return true;
  }

  bool boolean(const char* key, bool& out) {
    const Json* v = present(key);
    if (!v) return false;
    if (!v->is_boolean()) return wrong(key, "true or false");
    out = v->get<bool>();
    return true;
  }

  bool integer(const char* key, int& out) {
    const Json* v = present(key);
    if (!v) return false;
    if (!v->is_number_integer() || v->get<std::int64_t>() < INT_MIN ||
        v->get<std::int64_t>() > INT_MAX) {
      return wrong(key, "an integer");
    }
    out = v->get<int>();
    return true;
  }

 private:
  const Json* present(const char* key) {
    if (const Json* v = member(extras_, key)) return v;
    failure_.fail(not_ours("node '" + node_ + "' has no extras." + key));
    return nullptr;
  }
  bool wrong(const char* key, const std::string& expected) {
    return failure_.fail("node '" + node_ + "': extras." + key + " is not " + expected);
  }

  const Json& extras_;
  const std::string& node_;
  Failure& failure_;
};

// The extras against the ranges simulate and render need (value_range.h): lengths
// are coordinates, volume, area, mass and inertia derived quantities.
bool check_extras_ranges(const Part& part, Failure& failure) {
  const std::string where = "node '" + part.name + "': extras.";
  const std::pair<const char*, double> derived[] = {
      {"volume", part.volume}, {"area", part.area}, {"mass", part.mass}};
  for (const auto& [key, value] : derived) {
    if (!in_range(value, kDerivedRange)) return failure.fail(where + key + " " + kDerivedRange.says);
  }
  if (!in_range(part.inertia.data(), 9, kDerivedRange)) {
    return failure.fail(where + "inertia " + kDerivedRange.says);
  }
  const std::pair<const char*, Vec3> points[] = {{"centre_of_mass", part.centre_of_mass},
                                                 {"bbox_min", part.bbox_min},
                                                 {"bbox_max", part.bbox_max}};
  for (const auto& [key, value] : points) {
    if (!in_range(value, kCoordinateRange)) return failure.fail(where + key + " " + kCoordinateRange.says);
  }
  for (std::size_t i = 0; i < part.planes.size(); ++i) {
    if (!in_range(part.planes[i].data(), 4, kCoordinateRange)) {
      return failure.fail(where + "planes[" + std::to_string(i) + "] " + kCoordinateRange.says);
    }
  }
  return true;
}

bool read_part_extras(const Json& node, std::size_t parts, Part& part, Failure& failure) {
  const Json* extras = member(node, "extras");
  if (!extras || !extras->is_object()) {
    return failure.fail(not_ours("node '" + part.name + "' has no extras"));
  }
  NodeExtras e(*extras, part.name, failure);
  return e.number("volume", part.volume) && e.number("area", part.area) &&
         e.number("mass", part.mass) && e.vec3("centre_of_mass", part.centre_of_mass) &&
         e.array9("inertia", part.inertia) && e.vec3("bbox_min", part.bbox_min) &&
         e.vec3("bbox_max", part.bbox_max) && e.planes("planes", part.planes) &&
         e.boolean("closed", part.closed) && e.integer("cap_count", part.cap_count) &&
         e.neighbours("neighbours", parts, part.neighbours) && check_extras_ranges(part, failure);
}

// ---------------------------------------------------------------------------------------
// Meshes: primitives merged back into one Mesh per part.

// Which triangles one primitive gave, and which corner attributes it had.
struct PrimitiveRange {
  std::size_t first = 0, count = 0;
  bool normals = false, uvs = false;
};

class MeshAssembler {
 public:
  // label: what the messages call the mesh's owner ("part 'part_003'").
  MeshAssembler(const tinygltf::Model& gltf, std::string label, Failure& failure)
      : gltf_(gltf), label_(std::move(label)), failure_(failure) {}

  bool add_primitive(std::size_t index, const tinygltf::Primitive& p) {
    const std::string where = label_ + ": primitive " + std::to_string(index);
    if (p.mode != TINYGLTF_MODE_TRIANGLES) {
      return failure_.fail(where + " is not TRIANGLES (mode " + std::to_string(p.mode) + ")");
    }
    if (p.material < 0 || std::size_t(p.material) >= gltf_.materials.size()) {
      return failure_.fail(not_ours(where + " has no material"));
    }
    std::vector<double> pos, nrm, uv;
    std::vector<std::uint32_t> indices;
    if (!attribute(p, "POSITION", 3, pos, where, true)) return false;
    const std::size_t n = pos.size() / 3;
    if (!attribute(p, "NORMAL", 3, nrm, where, false) || !same_count(nrm, 3, n, where, "NORMAL") ||
        !attribute(p, "TEXCOORD_0", 2, uv, where, false) ||
        !same_count(uv, 2, n, where, "TEXCOORD_0") || !in_range_values(pos, 3, kCoordinateRange, where, "POSITION") ||
        !in_range_values(uv, 2, kFloatRange, where, "TEXCOORD_0") ||
        !in_range_values(nrm, 3, kFloatRange, where, "NORMAL") || !read_triangle_indices(p, n, indices, where)) {
      return false;
    }
    append(pos, nrm, uv, indices, static_cast<std::uint32_t>(p.material));
    return true;
  }

  Mesh finish() {
    fill_normals();
    fill_uvs();
    return std::move(mesh_);
  }

 private:
  bool attribute(const tinygltf::Primitive& p, const char* name, int components,
                 std::vector<double>& out, const std::string& where, bool required) {
    auto it = p.attributes.find(name);
    if (it == p.attributes.end()) {
      return !required || failure_.fail(where + " has no " + std::string(name));
    }
    std::string error;
    if (!detail::read_accessor(gltf_, it->second, components, out, error)) {
      return failure_.fail(where + " " + name + ": " + error);
    }
    return true;
  }

  bool same_count(const std::vector<double>& values, std::size_t components, std::size_t n,
                  const std::string& where, const char* name) {
    if (values.empty() || values.size() == components * n) return true;
    return failure_.fail(where + ": " + name + " count differs from POSITION's");
  }

  // NaN, infinities and huge floats stop here, named as the input's, before simulate's
  // mass properties and convex hulls (CGAL, GMP) or render see them.
  bool in_range_values(const std::vector<double>& values, std::size_t components, const ValueRange& range,
                       const std::string& where, const char* name) {
    const std::size_t bad = first_out_of_range(values, components, range);
    if (bad == values.size() / components) return true;
    return failure_.fail(where + " " + name + " " + std::to_string(bad) + " " + range.says);
  }

  bool read_triangle_indices(const tinygltf::Primitive& p, std::size_t vertices,
                             std::vector<std::uint32_t>& out, const std::string& where) {
    std::string error;
    if (p.indices < 0) {
      for (std::size_t i = 0; i < vertices; ++i) out.push_back(static_cast<std::uint32_t>(i));
    } else if (!detail::read_indices(gltf_, p.indices, out, error)) {
      return failure_.fail(where + " indices: " + error);
    }
    if (out.size() % 3 != 0) return failure_.fail(where + ": index count is not a multiple of 3");
    for (std::uint32_t i : out) {
      if (i >= vertices) return failure_.fail(where + ": index " + std::to_string(i) + " is out of range");
    }
    return true;
  }

  // The welded vertex of a written position. The key is the float's bits, with -0
  // folded onto +0 so the two zeros weld like the equal values they are.
  std::uint32_t vertex(const double* p) {
    std::array<std::uint32_t, 3> key;
    for (int k = 0; k < 3; ++k) key[k] = std::bit_cast<std::uint32_t>(static_cast<float>(p[k]) + 0.0f);
    auto [it, added] = weld_.try_emplace(key, static_cast<std::uint32_t>(mesh_.positions.size()));
    if (added) mesh_.positions.push_back({p[0], p[1], p[2]});
    return it->second;
  }

  void append(const std::vector<double>& pos, const std::vector<double>& nrm,
              const std::vector<double>& uv, const std::vector<std::uint32_t>& indices,
              std::uint32_t material) {
    ranges_.push_back({mesh_.triangles.size(), indices.size() / 3, !nrm.empty(), !uv.empty()});
    std::vector<std::uint32_t> welded(pos.size() / 3);
    for (std::size_t v = 0; v < welded.size(); ++v) welded[v] = vertex(&pos[3 * v]);
    for (std::size_t c = 0; c < indices.size(); c += 3) {
      mesh_.triangles.push_back({welded[indices[c]], welded[indices[c + 1]], welded[indices[c + 2]]});
      mesh_.triangle_material.push_back(material);
    }
    for (std::uint32_t i : indices) {
      mesh_.corner_normals.push_back(nrm.empty() ? Vec3{} : Vec3{nrm[3 * i], nrm[3 * i + 1], nrm[3 * i + 2]});
      mesh_.corner_uvs.push_back(uv.empty() ? Vec2{} : Vec2{uv[2 * i], uv[2 * i + 1]});
    }
  }

  // A primitive without normals in a part whose other primitives have them (not
  // something our writer produces) gets its faces' geometric normals.
  void fill_normals() {
    bool any = false;
    for (const PrimitiveRange& r : ranges_) any = any || r.normals;
    if (!any) {
      mesh_.corner_normals.clear();
      return;
    }
    for (const PrimitiveRange& r : ranges_) {
      if (r.normals) continue;
      for (std::size_t t = r.first; t < r.first + r.count; ++t) {
        const auto& tri = mesh_.triangles[t];
        const Vec3 p0 = mesh_.positions[tri[0]];
        Vec3 n = normalized(cross(mesh_.positions[tri[1]] - p0, mesh_.positions[tri[2]] - p0));
        if (n == Vec3{}) n = {0, 0, 1};
        for (int c = 0; c < 3; ++c) mesh_.corner_normals[3 * t + c] = n;
      }
    }
  }

  // The writer gives textured primitives (0, 0) UVs when the mesh has none; a part
  // whose UVs are all (0, 0) and that has a primitive without any had none.
  void fill_uvs() {
    bool any = false, all = true;
    for (const PrimitiveRange& r : ranges_) {
      any = any || r.uvs;
      all = all && r.uvs;
    }
    bool all_zero = true;
    for (const Vec2& uv : mesh_.corner_uvs) all_zero = all_zero && uv == Vec2{};
    if (!any || (!all && all_zero)) mesh_.corner_uvs.clear();
  }

  const tinygltf::Model& gltf_;
  std::string label_;
  Failure& failure_;
  Mesh mesh_;
  std::map<std::array<std::uint32_t, 3>, std::uint32_t> weld_;
  std::vector<PrimitiveRange> ranges_;
};

bool read_part_mesh(const tinygltf::Model& gltf, const tinygltf::Node& node, Part& part,
                    Failure& failure) {
  if (node.mesh < 0) return true;  // a part without triangles
  if (std::size_t(node.mesh) >= gltf.meshes.size()) {
    return failure.fail("node '" + node.name + "': mesh " + std::to_string(node.mesh) +
                        " does not exist");
  }
  MeshAssembler assembler(gltf, "part '" + part.name + "'", failure);
  const auto& primitives = gltf.meshes[node.mesh].primitives;
  for (std::size_t i = 0; i < primitives.size(); ++i) {
    if (!assembler.add_primitive(i, primitives[i])) return false;
  }
  part.mesh = assembler.finish();
  return true;
}

// ---------------------------------------------------------------------------------------
// Materials, images, asset.

bool read_materials(const tinygltf::Model& gltf, PartsScene& scene, Failure& failure) {
  for (const tinygltf::Material& m : gltf.materials) {
    const tinygltf::PbrMetallicRoughness& pbr = m.pbrMetallicRoughness;
    Material out;
    out.name = m.name;
    for (std::size_t i = 0; i < 4 && i < pbr.baseColorFactor.size(); ++i) {
      out.base_color[i] = pbr.baseColorFactor[i];
    }
    out.metallic = pbr.metallicFactor;
    out.roughness = pbr.roughnessFactor;
    out.double_sided = m.doubleSided;
    const int texture = pbr.baseColorTexture.index;
    if (texture >= 0) {
      if (std::size_t(texture) >= gltf.textures.size() || gltf.textures[texture].source < 0 ||
          std::size_t(gltf.textures[texture].source) >= gltf.images.size()) {
        return failure.fail("material '" + m.name + "': texture " + std::to_string(texture) +
                            " has no image");
      }
      out.base_color_image = gltf.textures[texture].source;
    }
    if (const char* problem = material_problem(out)) return failure.fail("material '" + m.name + "' " + problem);
    scene.materials.push_back(std::move(out));
  }
  return true;
}

// Every image, in file order, so base_color_image indices carry over unchanged.
bool read_images(const tinygltf::Model& gltf, PartsScene& scene, Failure& failure) {
  for (std::size_t i = 0; i < gltf.images.size(); ++i) {
    const tinygltf::Image& source = gltf.images[i];
    Image image{source.name, source.mimeType, {source.image.begin(), source.image.end()}};
    if (image.bytes.empty()) return failure.fail("image " + std::to_string(i) + " has no bytes");
    if (image.mime_type.empty()) image.mime_type = detail::image_mime_type(image.bytes);
    scene.images.push_back(std::move(image));
  }
  return true;
}

bool string_list(const Json& v, std::vector<std::string>& out) {
  if (!v.is_array()) return false;
  for (const Json& s : v) {
    if (!s.is_string()) return false;
    out.push_back(s.get<std::string>());
  }
  return true;
}

bool optional_string(const Json& extras, const char* key, std::string& out, Failure& failure) {
  const Json* v = member(extras, key);
  if (!v) return true;
  if (!v->is_string()) return failure.fail("asset.extras." + std::string(key) + " is not a string");
  out = v->get<std::string>();
  return true;
}

// asset.extras.inputs: [{"role", "name", "hash"}], each member a string.
bool read_inputs(const Json& extras, std::vector<InputRecord>& inputs, Failure& failure) {
  const Json* list = member(extras, "inputs");
  if (!list) return true;
  if (!list->is_array()) return failure.fail("asset.extras.inputs is not an array");
  for (std::size_t i = 0; i < list->size(); ++i) {
    const Json& item = (*list)[i];
    const std::string where = "asset.extras.inputs[" + std::to_string(i) + "]";
    if (!item.is_object()) return failure.fail(where + " is not an object");
    InputRecord& in = inputs.emplace_back();
    for (auto [key, field] : {std::pair{"role", &in.role}, {"name", &in.name}, {"hash", &in.hash}}) {
      const Json* v = member(item, key);
      if (!v || !v->is_string()) return failure.fail(where + "." + key + " is not a string");
      *field = v->get<std::string>();
    }
  }
  return true;
}

// Asset extras are optional (a hand-made file still simulates); wrong types are not.
// Without interior_material the contract's rule applies: the last material.
bool read_asset(const Json& doc, PartsScene& scene, Failure& failure) {
  const Json* asset = member(doc, "asset");
  const Json* found = asset ? member(*asset, "extras") : nullptr;
  const Json extras = found ? *found : Json::object();
  if (!optional_string(extras, "tool_version", scene.provenance.tool_version, failure) ||
      !read_inputs(extras, scene.provenance.inputs, failure)) {
    return false;
  }
  if (const Json* options = member(extras, "options"); options && !string_list(*options, scene.provenance.options)) {
    return failure.fail("asset.extras.options is not an array of strings");
  }
  const auto count = static_cast<std::int64_t>(scene.materials.size());
  scene.interior_material = static_cast<int>(count - 1);
  if (const Json* v = member(extras, "interior_material")) {
    if (!v->is_number_integer() || v->get<std::int64_t>() < -1 || v->get<std::int64_t>() >= count) {
      return failure.fail("asset.extras.interior_material is not -1 or a material index below " +
                          std::to_string(count));
    }
    scene.interior_material = v->get<int>();
  }
  return true;
}

// ---------------------------------------------------------------------------------------
// Scene and nodes.

// `chosen`: the root the caller picked among the scene's roots.
bool root_node(const tinygltf::Model& gltf, std::optional<int> chosen, int& root, Failure& failure) {
  if (gltf.scenes.empty()) return failure.fail(not_ours("no scene"));
  const int s = gltf.defaultScene >= 0 && std::size_t(gltf.defaultScene) < gltf.scenes.size()
                    ? gltf.defaultScene
                    : 0;
  const std::vector<int>& roots = gltf.scenes[s].nodes;
  if (!chosen && roots.size() != 1) {
    return failure.fail(not_ours("the scene has " + std::to_string(roots.size()) +
                                 " root nodes, not 1"));
  }
  root = chosen ? *chosen : roots[0];
  if (root < 0 || std::size_t(root) >= gltf.nodes.size()) {
    return failure.fail("root node " + std::to_string(root) + " does not exist");
  }
  return true;
}

bool read_part(const detail::GltfDocument& doc, int index, std::size_t parts, Part& part, Failure& failure) {
  const Json* nodes = member(doc.json, "nodes");
  if (index < 0 || std::size_t(index) >= doc.gltf.nodes.size() || !nodes ||
      !nodes->is_array() || std::size_t(index) >= nodes->size()) {
    return failure.fail("node " + std::to_string(index) + " does not exist");
  }
  const tinygltf::Node& node = doc.gltf.nodes[index];
  part.name = node.name;
  return read_part_extras((*nodes)[index], parts, part, failure) &&
         read_part_mesh(doc.gltf, node, part, failure);
}

// The part nodes under the root, in node order (the order our writer numbers parts
// in, which neighbour indices refer to), each with its parent's node (-1: the root)
// and its depth. A node reached twice or nested deeper than kMaxLevels is refused.
constexpr int kMaxLevels = 16;

struct PartNode {
  int node, parent_node, level;
};

// A node's extras.scenery: 1 when true, 0 when absent or false, -1 when it is not a
// boolean (a message in `failure`).
int scenery_mark(const detail::GltfDocument& doc, int node, Failure& failure) {
  const Json* nodes = member(doc.json, "nodes");
  if (!nodes || !nodes->is_array() || node < 0 || std::size_t(node) >= nodes->size()) return 0;
  const Json* extras = member((*nodes)[node], "extras");
  const Json* mark = extras ? member(*extras, "scenery") : nullptr;
  if (!mark) return 0;
  if (!mark->is_boolean()) {
    failure.fail("node " + std::to_string(node) + ": extras.scenery is not true or false");
    return -1;
  }
  return mark->get<bool>() ? 1 : 0;
}

// The part nodes and the scenery nodes (children of the root marked
// extras.scenery, after every part child), each list in node order.
bool part_nodes(const detail::GltfDocument& doc, int root, std::vector<PartNode>& out, std::vector<int>& scenery,
                Failure& failure) {
  const tinygltf::Model& gltf = doc.gltf;
  std::vector<int> seen(gltf.nodes.size(), 0);
  seen[root] = 1;
  std::vector<PartNode> stack;
  for (int child : gltf.nodes[root].children) {
    const int mark = scenery_mark(doc, child, failure);
    if (mark < 0) return false;
    if (mark == 0 && !scenery.empty()) {
      return failure.fail("node " + std::to_string(child) + ": a part after the scenery among the root's children");
    }
    if (mark == 0) {
      stack.push_back({child, -1, 1});
      continue;
    }
    if (std::size_t(child) >= gltf.nodes.size()) return failure.fail("node " + std::to_string(child) + " does not exist");
    if (seen[child]++) return failure.fail("node " + std::to_string(child) + " appears twice in the scene's tree");
    scenery.push_back(child);
  }
  while (!stack.empty()) {
    const PartNode at = stack.back();
    stack.pop_back();
    if (at.node < 0 || std::size_t(at.node) >= gltf.nodes.size())
      return failure.fail("node " + std::to_string(at.node) + " does not exist");
    if (seen[at.node]++) return failure.fail("node " + std::to_string(at.node) + " appears twice in the scene's tree");
    if (at.level > kMaxLevels)
      return failure.fail("node " + std::to_string(at.node) + " is nested deeper than " + std::to_string(kMaxLevels) + " levels");
    const int mark = scenery_mark(doc, at.node, failure);
    if (mark < 0) return false;
    if (mark > 0) return failure.fail("node " + std::to_string(at.node) + ": scenery must be a child of the root");
    out.push_back(at);
    for (int child : gltf.nodes[at.node].children) stack.push_back({child, at.node, at.level + 1});
  }
  std::sort(out.begin(), out.end(), [](const PartNode& a, const PartNode& b) { return a.node < b.node; });
  std::sort(scenery.begin(), scenery.end());
  return true;
}

// ---------------------------------------------------------------------------------------
// Scenery: a node in world space whose extras list the file's materials and images it
// owns ("materials": [i, ...], "images": [j, ...]), which come after the parts' own.

bool identity_transform(const tinygltf::Node& n) {
  const auto equals = [](const std::vector<double>& v, std::initializer_list<double> want) {
    return v.empty() || std::equal(v.begin(), v.end(), want.begin(), want.end());
  };
  return equals(n.matrix, {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}) && equals(n.translation, {0, 0, 0}) &&
         equals(n.rotation, {0, 0, 0, 1}) && equals(n.scale, {1, 1, 1});
}

// extras[key]: distinct integers below `limit`, into `out`; absent is an empty list
// unless `required`.
bool owned_indices(const Json& extras, const char* key, std::size_t limit, bool required, const std::string& label,
                   std::vector<int>& out, Failure& failure) {
  const Json* list = member(extras, key);
  if (!list && !required) return true;
  const std::string expected = label + ": extras." + key + " is not an array of distinct indices below " +
                               std::to_string(limit);
  if (!list) return failure.fail(not_ours(label + " has no extras." + key));
  if (!list->is_array() || (required && list->empty())) return failure.fail(expected);
  for (const Json& v : *list) {
    if (!v.is_number_integer() || v.get<std::int64_t>() < 0 || v.get<std::int64_t>() >= std::int64_t(limit))
      return failure.fail(expected);
    const int i = v.get<int>();
    if (std::find(out.begin(), out.end(), i) != out.end()) return failure.fail(expected);
    out.push_back(i);
  }
  return true;
}

int local_index(const std::vector<int>& owned, int file_index) {
  const auto it = std::find(owned.begin(), owned.end(), file_index);
  return it == owned.end() ? -1 : int(it - owned.begin());
}

// `materials` and `images`: every one of the file's, as read. What the scenery owns is
// appended to `claimed_*` in its own order.
bool read_scenery(const detail::GltfDocument& doc, int index, const std::vector<Material>& materials,
                  const std::vector<Image>& images, Scenery& out, std::vector<int>& claimed_materials,
                  std::vector<int>& claimed_images, Failure& failure) {
  const tinygltf::Node& node = doc.gltf.nodes[index];
  out.name = node.name;
  const std::string label = "scenery '" + node.name + "'";
  if (!node.children.empty()) return failure.fail(label + " has children");
  if (!identity_transform(node))
    return failure.fail(label + " has a transform (scenery is written in world space, untransformed)");
  const Json& extras = *member((*member(doc.json, "nodes"))[index], "extras");  // scenery_mark found them
  std::vector<int> own_materials, own_images;
  if (!owned_indices(extras, "materials", materials.size(), true, label, own_materials, failure) ||
      !owned_indices(extras, "images", images.size(), false, label, own_images, failure))
    return false;
  for (int m : own_materials) {
    Material material = materials[std::size_t(m)];
    if (material.base_color_image >= 0) {
      const int local = local_index(own_images, material.base_color_image);
      if (local < 0)
        return failure.fail(label + ": material '" + material.name + "' uses image " +
                            std::to_string(material.base_color_image) + ", which is not in its extras.images");
      material.base_color_image = local;
    }
    out.materials.push_back(std::move(material));
  }
  for (int i : own_images) out.images.push_back(images[std::size_t(i)]);
  if (node.mesh >= 0) {
    if (std::size_t(node.mesh) >= doc.gltf.meshes.size())
      return failure.fail(label + ": mesh " + std::to_string(node.mesh) + " does not exist");
    MeshAssembler assembler(doc.gltf, label, failure);
    const auto& primitives = doc.gltf.meshes[node.mesh].primitives;
    for (std::size_t i = 0; i < primitives.size(); ++i) {
      if (!assembler.add_primitive(i, primitives[i])) return false;
      const int local = local_index(own_materials, primitives[i].material);
      if (local < 0)
        return failure.fail(label + ": primitive " + std::to_string(i) + " uses material " +
                            std::to_string(primitives[i].material) + ", which is not in its extras.materials");
    }
    out.mesh = assembler.finish();
    for (std::uint32_t& m : out.mesh.triangle_material) m = std::uint32_t(local_index(own_materials, int(m)));
  }
  claimed_materials.insert(claimed_materials.end(), own_materials.begin(), own_materials.end());
  claimed_images.insert(claimed_images.end(), own_images.begin(), own_images.end());
  return true;
}

// What the scenery claimed must be the file's last `claimed.size()` entries, in
// order: the parts keep the ones before, with their indices unchanged.
bool trailing(const std::vector<int>& claimed, std::size_t total) {
  const std::size_t first = total - claimed.size();
  for (std::size_t k = 0; k < claimed.size(); ++k)
    if (claimed[k] != int(first + k)) return false;
  return true;
}

// Reads the scenery nodes, then leaves in `scene` only the parts' materials and images.
bool read_all_scenery(const detail::GltfDocument& doc, const std::vector<int>& nodes, PartsScene& scene,
                      Failure& failure) {
  std::vector<int> claimed_materials, claimed_images;
  for (int node : nodes) {
    Scenery scenery;
    if (!read_scenery(doc, node, scene.materials, scene.images, scenery, claimed_materials, claimed_images, failure))
      return false;
    scene.scenery.push_back(std::move(scenery));
  }
  if (!trailing(claimed_materials, scene.materials.size()))
    return failure.fail("the scenery's extras.materials are not the file's last materials, in node order");
  if (!trailing(claimed_images, scene.images.size()))
    return failure.fail("the scenery's extras.images are not the file's last images, in node order");
  scene.materials.resize(scene.materials.size() - claimed_materials.size());
  scene.images.resize(scene.images.size() - claimed_images.size());
  for (const Material& m : scene.materials) {
    if (m.base_color_image >= int(scene.images.size()))
      return failure.fail("material '" + m.name + "' uses image " + std::to_string(m.base_color_image) +
                          ", which belongs to the scenery");
  }
  return true;
}

bool read_scene(const detail::GltfDocument& doc, std::optional<int> chosen_root, PartsScene& scene,
                Failure& failure) {
  int root = 0;
  std::vector<PartNode> nodes;
  std::vector<int> scenery;
  if (!root_node(doc.gltf, chosen_root, root, failure) || !read_images(doc.gltf, scene, failure) ||
      !read_materials(doc.gltf, scene, failure) || !part_nodes(doc, root, nodes, scenery, failure) ||
      !read_all_scenery(doc, scenery, scene, failure) || !read_asset(doc.json, scene, failure)) {
    return false;
  }
  scene.root_name = doc.gltf.nodes[root].name;
  std::vector<int> part_of_node(doc.gltf.nodes.size(), -1);
  for (const PartNode& n : nodes) {
    Part part;
    if (!read_part(doc, n.node, nodes.size(), part, failure)) return false;
    part.level = n.level;
    if (n.parent_node >= 0) {
      part.parent = part_of_node[n.parent_node];
      if (part.parent < 0) return failure.fail("node " + std::to_string(n.node) + " comes before its parent node");
    }
    for (std::uint32_t m : part.mesh.triangle_material) {
      if (m >= scene.materials.size())
        return failure.fail("part '" + part.name + "' uses material " + std::to_string(m) +
                            ", which belongs to the scenery");
    }
    part_of_node[n.node] = static_cast<int>(scene.parts.size());
    scene.parts.push_back(std::move(part));
  }
  return true;
}

Result<PartsScene> read_checked(const std::vector<std::uint8_t>& bytes, const std::string& name,
                                const std::string& base_dir) {
  detail::GltfDocument doc;
  std::string error;
  if (!detail::load_document(bytes, base_dir, doc, error)) return input_error(name + ": " + error);
  PartsScene scene;
  Failure failure;
  if (!read_scene(doc, std::nullopt, scene, failure)) return input_error(name + ": " + failure.message);
  return scene;
}

}  // namespace

bool detail::is_scenery_node(const GltfDocument& doc, int node) {
  Failure ignored;
  return scenery_mark(doc, node, ignored) > 0;
}

bool detail::read_parts_document(const GltfDocument& doc, std::optional<int> root, PartsScene& scene,
                                 Failure& failure) {
  return read_scene(doc, root, scene, failure);
}

Result<PartsScene> read_parts_scene_bytes(const std::vector<std::uint8_t>& bytes, const std::string& display_name,
                                         const std::string& base_dir) {
  return guard(display_name, "reading the parts", [&] { return read_checked(bytes, display_name, base_dir); });
}

Result<PartsScene> read_parts_scene(const std::string& path) {
  return read_path_with(path, [](const auto& bytes, const std::string& name, const std::string& dir) {
    return read_parts_scene_bytes(bytes, name, dir);
  });
}

}  // namespace shardkit::io
