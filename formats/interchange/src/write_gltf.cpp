// Writes a PartsScene as glTF 2.0: GLB, or .gltf with the buffer embedded as a data URI.
// The layout is the output contract (docs/fracture.md, "Output contract").
//
// The JSON is built with nlohmann::ordered_json instead of tinygltf's writer, so this file
// alone fixes the key order, which defaults are written and how numbers are printed.
// nlohmann prints a double in the shortest form that parses back to the same bits, which
// is what lets a reader get the exact extras values back.
#include "shardkit/io/write_gltf.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cctype>
#include <cmath>
#include <cstring>
#include <exception>
#include <functional>
#include <limits>
#include <memory>
#include <new>
#include <string>
#include <string_view>
#include <vector>

#include "gltf_writer_core.h"
#include "json_text.h"
#include "shardkit/parallel.h"
#include "shardkit/guard.h"
#include "shardkit/io/atomic_file.h"
#include "shardkit/text.h"

namespace shardkit::io {
namespace detail {
namespace {

static_assert(std::endian::native == std::endian::little,
              "the binary chunk is written by copying host floats and integers");

constexpr int kTriangles = 4;
constexpr int kLinear = 9729;
constexpr int kLinearMipmapLinear = 9987;
constexpr int kRepeat = 10497;

// ---------------------------------------------------------------------------------------
// Input checks. A scene that breaks them is a bug upstream, so they are internal errors;
// catching them here keeps an invalid file from ever being written.

// `owner` and `what` are joined only for the message: ten thousand parts of twenty
// planes each are checked, and almost always pass.
Status check_finite(const double* v, std::size_t n, const std::string& owner, const char* what) {
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(v[i])) return internal_error(owner + what + " is not finite");
  }
  return {};
}

Status check_finite(double v, const std::string& owner, const char* what) { return check_finite(&v, 1, owner, what); }

// Positions must also fit a float, the type they are written as.
Status check_positions(const Mesh& mesh, const std::string& name) {
  constexpr double kFloatMax = std::numeric_limits<float>::max();
  for (const Vec3& p : mesh.positions) {
    for (int k = 0; k < 3; ++k) {
      if (!std::isfinite(p[k]) || std::abs(p[k]) > kFloatMax) {
        return internal_error(name + ": vertex position is not a finite float");
      }
    }
  }
  return {};
}

Status check_mesh(const Mesh& mesh, std::size_t material_count, const std::string& name) {
  const std::size_t n = mesh.triangles.size();
  if (mesh.triangle_material.size() != n) {
    return internal_error(name + ": triangle_material has " +
                          std::to_string(mesh.triangle_material.size()) + " entries for " +
                          std::to_string(n) + " triangles");
  }
  if (mesh.has_normals() && mesh.corner_normals.size() != 3 * n) {
    return internal_error(name + ": corner_normals is not 3 per triangle");
  }
  if (mesh.has_uvs() && mesh.corner_uvs.size() != 3 * n) {
    return internal_error(name + ": corner_uvs is not 3 per triangle");
  }
  for (std::size_t t = 0; t < n; ++t) {
    for (std::uint32_t v : mesh.triangles[t]) {
      if (v >= mesh.positions.size()) {
        return internal_error(name + ": triangle " + std::to_string(t) +
                              " uses a vertex index out of range");
      }
    }
    if (mesh.triangle_material[t] >= material_count) {
      return internal_error(name + ": triangle " + std::to_string(t) +
                            " uses a material index out of range");
    }
  }
  for (const Vec2& uv : mesh.corner_uvs) {
    if (!std::isfinite(uv.x) || !std::isfinite(uv.y)) {
      return internal_error(name + ": texture coordinate is not finite");
    }
  }
  return check_positions(mesh, name);
}

Status check_part(const Part& part, std::size_t material_count) {
  const std::string& n = part.name;
  const std::array<double, 3> scalars{part.volume, part.area, part.mass};
  if (Status s = check_finite(scalars.data(), 3, n, ": volume, area or mass"); !s) return s;
  if (Status s = check_finite(part.inertia.data(), 9, n, ": inertia"); !s) return s;
  for (const Vec3& v : {part.centre_of_mass, part.bbox_min, part.bbox_max}) {
    if (!is_finite(v)) return internal_error(n + ": centre of mass or bounding box is not finite");
  }
  for (const auto& plane : part.planes) {
    if (Status s = check_finite(plane.data(), 4, n, ": cut plane"); !s) return s;
  }
  return check_mesh(part.mesh, material_count, n);
}

Status check_materials(const std::vector<Material>& materials, std::size_t image_count, const std::string& owner) {
  for (const Material& m : materials) {
    const std::string what = owner + "material '" + m.name + "'";
    if (Status s = check_finite(m.base_color.data(), 4, what, ": base colour"); !s) return s;
    if (Status s = check_finite(m.metallic, what, ": metallic"); !s) return s;
    if (Status s = check_finite(m.roughness, what, ": roughness"); !s) return s;
    if (m.base_color_image >= static_cast<int>(image_count)) {
      return internal_error(what + ": image index out of range");
    }
  }
  return {};
}

Status check_images(const std::vector<Image>& images, const std::string& owner) {
  for (const Image& image : images) {
    if (image.bytes.empty()) return internal_error(owner + "image '" + image.name + "' has no bytes");
    if (image.mime_type != "image/png" && image.mime_type != "image/jpeg") {
      return internal_error(owner + "image '" + image.name + "' has MIME type '" + image.mime_type +
                            "', not image/png or image/jpeg");
    }
  }
  return {};
}

std::string scenery_label(const Scenery& s) { return "scenery '" + s.name + "'"; }

Status check_scene(const PartsScene& scene) {
  if (Status s = check_materials(scene.materials, scene.images.size(), ""); !s) return s;
  if (Status s = check_images(scene.images, ""); !s) return s;
  for (const Scenery& scenery : scene.scenery) {
    const std::string label = scenery_label(scenery);
    if (scenery.materials.empty()) return internal_error(label + " has no material");
    if (Status s = check_materials(scenery.materials, scenery.images.size(), label + ": "); !s) return s;
    if (Status s = check_images(scenery.images, label + ": "); !s) return s;
    if (Status s = check_mesh(scenery.mesh, scenery.materials.size(), label); !s) return s;
  }
  return {};  // the parts are checked as they are built (add_parts)
}

// ---------------------------------------------------------------------------------------
// Per-corner normals, made unit length in float: the validator rejects non-unit normals.

// Scales by the largest component first so huge or tiny vectors don't overflow to inf
// or underflow to zero in the dot product.
bool unit_float(Vec3 v, std::array<float, 3>& out) {
  const double m = std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
  if (!(m > 0) || !std::isfinite(m)) return false;
  v = v / m;
  v = v / length(v);
  out = {static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z)};
  return true;
}

std::array<float, 3> face_normal(const Mesh& mesh, std::size_t t) {
  const auto& tri = mesh.triangles[t];
  const Vec3 p0 = mesh.positions[tri[0]];
  std::array<float, 3> n;
  if (unit_float(cross(mesh.positions[tri[1]] - p0, mesh.positions[tri[2]] - p0), n)) return n;
  return {0.0f, 0.0f, 1.0f};  // degenerate face: any unit vector validates
}

void corner_normals(const Mesh& mesh, std::vector<std::array<float, 3>>& out) {
  out.resize(mesh.corner_normals.size());
  for (std::size_t c = 0; c < out.size(); ++c) {
    if (!unit_float(mesh.corner_normals[c], out[c])) out[c] = face_normal(mesh, c / 3);
  }
}

using CornerAttributes = std::array<std::uint32_t, 5>;  // normal bits, then uv bits

// Per-thread working arrays, reused from part to part: ten thousand parts would
// otherwise allocate and fault in fresh memory for every one of them.
struct Scratch {
  std::vector<std::array<float, 3>> normals;
  std::vector<CornerAttributes> attrs;
  std::vector<std::uint32_t> start, order, fill, group, vertex_of, indices, first_corner;
  std::vector<std::vector<std::uint32_t>> by_material;
  std::string node, mesh, views, accessors;
};

Scratch& scratch() {
  thread_local Scratch s;
  return s;
}

struct CornerData {
  const Mesh& mesh;
  const std::vector<std::array<float, 3>>& normals;  // empty when the mesh has none
  bool write_uvs;  // the mesh has UVs, or the material's texture needs TEXCOORD_0
};

std::array<float, 2> corner_uv(const CornerData& data, std::size_t c) {
  if (!data.mesh.has_uvs()) return {0.0f, 0.0f};
  const Vec2 uv = data.mesh.corner_uvs[c];
  return {static_cast<float>(uv.x), static_cast<float>(uv.y)};
}

// Mesh corner index, and position index, of the primitive's corner k.
std::size_t mesh_corner(const std::vector<std::uint32_t>& triangles, std::size_t k) {
  return 3 * std::size_t{triangles[k / 3]} + k % 3;
}

std::uint32_t corner_position(const Mesh& mesh, const std::vector<std::uint32_t>& triangles,
                              std::size_t k) {
  return mesh.triangles[triangles[k / 3]][k % 3];
}

void corner_attributes(const CornerData& data, const std::vector<std::uint32_t>& triangles,
                       std::vector<CornerAttributes>& out) {
  out.assign(3 * triangles.size(), CornerAttributes{});
  for (std::size_t k = 0; k < out.size(); ++k) {
    const std::size_t c = mesh_corner(triangles, k);
    if (!data.normals.empty()) {
      for (int i = 0; i < 3; ++i) out[k][i] = std::bit_cast<std::uint32_t>(data.normals[c][i]);
    }
    if (data.write_uvs) {
      const auto uv = corner_uv(data, c);
      out[k][3] = std::bit_cast<std::uint32_t>(uv[0]);
      out[k][4] = std::bit_cast<std::uint32_t>(uv[1]);
    }
  }
}

// Within one position's bucket, labels each corner with a representative corner of
// its attribute class (group[k]); any label shared by exactly the equal corners will
// do, since vertices are numbered by first use afterwards. Small buckets are scanned;
// large ones (a fan's centre) are sorted so the cost stays n log n.
void match_bucket(std::uint32_t* begin, std::uint32_t* end,
                  const std::vector<CornerAttributes>& attrs, std::vector<std::uint32_t>& group) {
  if (end - begin <= 16) {
    for (std::uint32_t* i = begin; i != end; ++i) {
      group[*i] = *i;
      for (std::uint32_t* j = begin; j != i; ++j) {
        if (attrs[*j] == attrs[*i]) {
          group[*i] = group[*j];
          break;
        }
      }
    }
    return;
  }
  std::sort(begin, end, [&](std::uint32_t a, std::uint32_t b) { return attrs[a] < attrs[b]; });
  for (std::uint32_t* i = begin; i != end; ++i) {
    const bool same = i != begin && attrs[*i] == attrs[*(i - 1)];
    group[*i] = same ? group[*(i - 1)] : *i;
  }
}

// s.group[k] for every corner of the primitive: equal labels exactly for equal keys.
void corner_groups(const CornerData& data, const std::vector<std::uint32_t>& triangles, Scratch& s) {
  corner_attributes(data, triangles, s.attrs);
  const std::size_t n = s.attrs.size();
  // Counting sort of the corners by position index: bucket p is order[start[p], start[p+1]).
  s.start.assign(data.mesh.positions.size() + 1, 0);
  for (std::size_t k = 0; k < n; ++k) ++s.start[corner_position(data.mesh, triangles, k) + 1];
  for (std::size_t p = 1; p < s.start.size(); ++p) s.start[p] += s.start[p - 1];
  s.order.resize(n);
  s.fill.assign(s.start.begin(), s.start.end() - 1);
  for (std::size_t k = 0; k < n; ++k) {
    s.order[s.fill[corner_position(data.mesh, triangles, k)]++] = static_cast<std::uint32_t>(k);
  }
  s.group.resize(n);
  for (std::size_t p = 0; p + 1 < s.start.size(); ++p) {
    match_bucket(s.order.data() + s.start[p], s.order.data() + s.start[p + 1], s.attrs, s.group);
  }
}

// ---------------------------------------------------------------------------------------
// Parts as JSON text and buffer bytes. Each part is built in two parallel passes: its
// primitives (vertex de-duplication, straight into the part's bytes), then, once a
// sequential prefix sum has placed every part's views and accessors, its views,
// accessors and mesh text. Every part writes only its own slots, so the bytes do not
// depend on the thread count.

std::size_t align4(std::size_t n) { return (n + 3) & ~std::size_t{3}; }

// One primitive of a part: where its views lie in the part's bytes.
struct Primitive {
  int material = 0;
  std::size_t vertex_count = 0, index_count = 0;
  std::size_t positions = 0, normals = 0, uvs = 0, indices = 0;  // byte offsets in PartBuild::bytes
  bool has_normals = false, has_uvs = false;
  std::array<double, 6> bounds{};  // POSITION min then max, of the floats written
  // Below 65536 vertices no index reaches 65535, UNSIGNED_SHORT's primitive-restart value.
  bool narrow() const { return vertex_count < 65536; }
};

// One bufferView's worth of a primitive: its place in the part's bytes and its target.
struct ViewBlob {
  std::size_t offset, size;
  int target;
};

struct PartBuild {
  std::vector<Primitive> primitives;
  // The part's views in buffer order (POSITION, NORMAL, TEXCOORD_0, indices of each
  // primitive), each 4-aligned, the whole padded to 4: the file's bytes as they lie.
  std::vector<std::uint8_t> bytes;
  std::size_t first_view = 0, first_accessor = 0, first_byte = 0;
  // The node, mesh, views and accessors JSON back to back, one allocation a part.
  std::string text;
  std::size_t node_end = 0, mesh_end = 0, views_end = 0;
  std::string_view node() const { return std::string_view(text).substr(0, node_end); }
  std::string_view mesh() const { return std::string_view(text).substr(node_end, mesh_end - node_end); }
  std::string_view views() const { return std::string_view(text).substr(mesh_end, views_end - mesh_end); }
  std::string_view accessors() const { return std::string_view(text).substr(views_end); }
};

template <class T>
void put_values(std::vector<std::uint8_t>& bytes, std::size_t at, const T* values, std::size_t count) {
  std::memcpy(bytes.data() + at, values, count * sizeof(T));
}

// Appends the primitive of `triangles` (indices into the mesh's, all of one material)
// to the part's bytes: vertices numbered in order of first use, so the index buffer
// reads front to back.
Primitive build_primitive(const CornerData& data, const std::vector<std::uint32_t>& triangles, Scratch& s,
                          std::vector<std::uint8_t>& bytes) {
  corner_groups(data, triangles, s);
  constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
  const std::size_t n = s.group.size();
  s.vertex_of.assign(n, kNone);  // indexed by group label
  s.indices.resize(n);
  s.first_corner.clear();
  for (std::size_t k = 0; k < n; ++k) {
    std::uint32_t& v = s.vertex_of[s.group[k]];
    if (v == kNone) {
      v = static_cast<std::uint32_t>(s.first_corner.size());
      s.first_corner.push_back(static_cast<std::uint32_t>(k));
    }
    s.indices[k] = v;
  }
  Primitive p;
  p.vertex_count = s.first_corner.size();
  p.index_count = n;
  p.has_normals = !data.normals.empty();
  p.has_uvs = data.write_uvs;
  const std::size_t vc = p.vertex_count;
  std::size_t at = bytes.size();  // 4-aligned: every view before is padded
  p.positions = at;
  at += 12 * vc;
  p.normals = at;
  at += p.has_normals ? 12 * vc : 0;
  p.uvs = at;
  at += p.has_uvs ? 8 * vc : 0;
  p.indices = at;
  at = align4(at + n * (p.narrow() ? 2 : 4));
  bytes.resize(at, 0);
  std::array<float, 6> box{};
  for (std::size_t v = 0; v < vc; ++v) {
    const std::size_t k = s.first_corner[v];
    const Vec3 q = data.mesh.positions[corner_position(data.mesh, triangles, k)];
    const float xyz[3] = {static_cast<float>(q.x), static_cast<float>(q.y), static_cast<float>(q.z)};
    put_values(bytes, p.positions + 12 * v, xyz, 3);
    for (int i = 0; i < 3; ++i) {
      box[i] = v == 0 ? xyz[i] : std::min(box[i], xyz[i]);
      box[3 + i] = v == 0 ? xyz[i] : std::max(box[3 + i], xyz[i]);
    }
    const std::size_t c = mesh_corner(triangles, k);
    if (p.has_normals) put_values(bytes, p.normals + 12 * v, data.normals[c].data(), 3);
    if (p.has_uvs) put_values(bytes, p.uvs + 8 * v, corner_uv(data, c).data(), 2);
  }
  for (int i = 0; i < 6; ++i) p.bounds[i] = box[i];
  if (p.narrow()) {
    for (std::size_t k = 0; k < n; ++k) {
      const auto index = static_cast<std::uint16_t>(s.indices[k]);
      put_values(bytes, p.indices + 2 * k, &index, 1);
    }
  } else {
    put_values(bytes, p.indices, s.indices.data(), n);
  }
  return p;
}

// One primitive per material used, in ascending material index: the interior material
// is the scene's last, so cap primitives come last.
void build_primitives(const Mesh& mesh, const std::vector<Material>& materials, PartBuild& out) {
  Scratch& s = scratch();
  s.by_material.resize(std::max(s.by_material.size(), materials.size()));
  for (auto& list : s.by_material) list.clear();
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    s.by_material[mesh.triangle_material[t]].push_back(static_cast<std::uint32_t>(t));
  }
  corner_normals(mesh, s.normals);
  // The part's bytes: a first guess that a closed part's corners share vertices six
  // ways, so most parts need no second allocation.
  out.bytes.reserve(mesh.triangles.size() * (mesh.has_uvs() ? 18 : 14) + 64);
  for (std::size_t m = 0; m < materials.size(); ++m) {
    if (s.by_material[m].empty()) continue;
    // A texture without TEXCOORD_0 is a validation error, so such a primitive gets
    // (0, 0) texture coordinates when the mesh has none.
    const bool textured = materials[m].base_color_image >= 0;
    const CornerData data{mesh, s.normals, mesh.has_uvs() || textured};
    out.primitives.push_back(build_primitive(data, s.by_material[m], s, out.bytes));
    out.primitives.back().material = static_cast<int>(m);
  }
}

// The views of a part's primitives in buffer order: POSITION, NORMAL, TEXCOORD_0,
// indices for each.
std::vector<ViewBlob> part_views(const PartBuild& b) {
  std::vector<ViewBlob> views;
  for (const Primitive& p : b.primitives) {
    views.push_back({p.positions, 12 * p.vertex_count, kArrayBuffer});
    if (p.has_normals) views.push_back({p.normals, 12 * p.vertex_count, kArrayBuffer});
    if (p.has_uvs) views.push_back({p.uvs, 8 * p.vertex_count, kArrayBuffer});
    views.push_back({p.indices, p.index_count * (p.narrow() ? 2 : 4), kElementArrayBuffer});
  }
  return views;
}

void put_integers(std::string& out, const std::vector<std::size_t>& v) {
  out += '[';
  for (std::size_t k = 0; k < v.size(); ++k) {
    if (k > 0) out += ',';
    put_integer(out, static_cast<long long>(v[k]));
  }
  out += ']';
}

void put_extras(std::string& out, const Part& part) {
  put_key(out, "volume", true);
  put_number(out, part.volume);
  put_key(out, "area");
  put_number(out, part.area);
  put_key(out, "mass");
  put_number(out, part.mass);
  put_key(out, "centre_of_mass");
  put_vec3(out, part.centre_of_mass);
  put_key(out, "inertia");
  put_numbers(out, part.inertia.data(), 9);
  put_key(out, "bbox_min");
  put_vec3(out, part.bbox_min);
  put_key(out, "bbox_max");
  put_vec3(out, part.bbox_max);
  put_key(out, "planes");
  out += '[';
  for (std::size_t i = 0; i < part.planes.size(); ++i) {
    if (i > 0) out += ',';
    put_numbers(out, part.planes[i].data(), 4);
  }
  out += ']';
  put_key(out, "closed");
  out += part.closed ? "true" : "false";
  put_key(out, "cap_count");
  put_integer(out, part.cap_count);
  put_key(out, "neighbours");
  out += '[';
  for (std::size_t i = 0; i < part.neighbours.size(); ++i) {
    if (i > 0) out += ',';
    out += "{\"part\":";
    put_integer(out, part.neighbours[i].part);
    out += ",\"area\":";
    put_number(out, part.neighbours[i].area);
    out += '}';
  }
  out += ']';
  put_key(out, "level");
  put_integer(out, part.level);
  put_key(out, "parent");
  put_integer(out, part.parent);
}

// Node 1 + i is part i: a child of the root or of its parent part's node, translated
// from the parent's centre of mass, so world positions come out the same. A part
// without triangles gets no mesh (a glTF mesh needs at least one primitive) but keeps
// its node and extras.
void put_node(std::string& out, const PartsScene& scene, std::size_t i, long long mesh,
              const std::vector<std::size_t>& children) {
  const Part& part = scene.parts[i];
  const bool nested = part.parent >= 0 && static_cast<std::size_t>(part.parent) < i;
  out += '{';
  put_key(out, "name", true);
  put_string(out, part.name);
  if (mesh >= 0) {
    put_key(out, "mesh");
    put_integer(out, mesh);
  }
  put_key(out, "translation");
  put_vec3(out, nested ? part.centre_of_mass - scene.parts[part.parent].centre_of_mass : part.centre_of_mass);
  put_key(out, "extras");
  out += '{';
  put_extras(out, part);
  out += '}';
  if (!children.empty()) {
    put_key(out, "children");
    put_integers(out, children);
  }
  out += '}';
}

// The part's views, accessors and mesh, at the indices and offsets the prefix sum gave
// it, appended to its text after its node. Its bytes are written as they lie.
void place_part(const std::string& name, PartBuild& b) {
  Scratch& s = scratch();
  if (b.primitives.empty()) return;
  s.mesh.clear();
  s.views.clear();
  s.accessors.clear();
  std::size_t view = b.first_view;
  for (const ViewBlob& v : part_views(b))
    BinaryBuffer::append_view_text(s.views, view++, b.first_byte + v.offset, v.size, v.target);
  std::size_t accessor = b.first_accessor;
  view = b.first_view;
  auto add = [&](const char* key, int component, std::size_t count, const char* type, const double* bounds) {
    if (key) {
      put_string(s.mesh, key);
      s.mesh += ':';
    }
    Accessors::append_text(s.accessors, accessor, static_cast<int>(view++), component, count, type, bounds,
                           bounds ? 3 : 0);
    put_integer(s.mesh, static_cast<long long>(accessor++));
  };
  s.mesh += '{';
  put_key(s.mesh, "name", true);
  put_string(s.mesh, name);
  s.mesh += ",\"primitives\":[";
  for (std::size_t k = 0; k < b.primitives.size(); ++k) {
    const Primitive& p = b.primitives[k];
    if (k > 0) s.mesh += ',';
    s.mesh += "{\"attributes\":{";
    add("POSITION", kFloat, p.vertex_count, "VEC3", p.bounds.data());
    if (p.has_normals) {
      s.mesh += ',';
      add("NORMAL", kFloat, p.vertex_count, "VEC3", nullptr);
    }
    if (p.has_uvs) {
      s.mesh += ',';
      add("TEXCOORD_0", kFloat, p.vertex_count, "VEC2", nullptr);
    }
    s.mesh += "},\"indices\":";
    add(nullptr, p.narrow() ? kUnsignedShort : kUnsignedInt, p.index_count, "SCALAR", nullptr);
    s.mesh += ",\"material\":";
    put_integer(s.mesh, p.material);
    s.mesh += ",\"mode\":";
    put_integer(s.mesh, kTriangles);
    s.mesh += '}';
  }
  s.mesh += "]}";
}

// The part's node and the rest (place_part) as one string, of one allocation.
void part_text(const PartsScene& scene, std::size_t i, long long mesh, const std::vector<std::size_t>& children,
               PartBuild& b) {
  Scratch& s = scratch();
  s.node.clear();
  put_node(s.node, scene, i, mesh, children);
  place_part(scene.parts[i].name, b);
  const bool placed = !b.primitives.empty();
  b.text.reserve(s.node.size() + (placed ? s.mesh.size() + s.views.size() + s.accessors.size() : 0));
  b.text += s.node;
  b.node_end = b.text.size();
  if (placed) b.text += s.mesh;
  b.mesh_end = b.text.size();
  if (placed) b.text += s.views;
  b.views_end = b.text.size();
  if (placed) b.text += s.accessors;
}

std::size_t accessor_count(const PartBuild& b) {
  std::size_t n = 0;
  for (const Primitive& p : b.primitives) n += 2 + p.has_normals + p.has_uvs;
  return n;
}

// Every part's views and accessors placed, with its node, mesh, views and accessors as
// JSON text (kept per part, so the document is never copied together). Views and
// accessors added later (images, extensions) follow them in the buffer's and the
// accessors' own lists.
struct PartsText {
  std::string root;               // node 0
  std::vector<PartBuild> parts;   // text and bytes of each part
};

Result<PartsText> add_parts(const PartsScene& scene, BinaryBuffer& buffer, Accessors& accessors,
                            const Progress& progress) {
  const std::size_t n = scene.parts.size();
  PartsText text;
  std::vector<PartBuild>& builds = text.parts;
  builds.resize(n);
  const Parallel parallel;
  // Node i's mesh is its number among the parts with triangles, known before their
  // primitives are: a part has a mesh when it has a triangle.
  std::vector<std::vector<std::size_t>> children(n + 1);  // [0]: the root's
  std::vector<long long> mesh_index(n, -1);
  long long meshes = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const int parent = scene.parts[i].parent;
    const bool nested = parent >= 0 && static_cast<std::size_t>(parent) < i;
    children[nested ? static_cast<std::size_t>(parent) + 1 : 0].push_back(i + 1);
    if (!scene.parts[i].mesh.triangles.empty()) mesh_index[i] = meshes++;
  }
  // The scenery's nodes follow the parts' (add_scenery), children of the root too.
  for (std::size_t k = 0; k < scene.scenery.size(); ++k) children[0].push_back(n + 1 + k);
  // Each part is checked, then built; the first failing part (in order) is reported.
  std::vector<Status> checked(n);
  parallel.for_each(n, [&](std::size_t i) {
    checked[i] = check_part(scene.parts[i], scene.materials.size());
    if (checked[i]) build_primitives(scene.parts[i].mesh, scene.materials, builds[i]);
  });
  for (Status& s : checked)
    if (!s) return s.error();
  if (progress) progress(n / 2, n);
  // The parts' data is the buffer's first region (nothing is in the buffer yet). Each
  // part's bytes are a multiple of 4 long, so every part starts 4-aligned.
  std::size_t offset = 0, view = buffer.view_count, accessor = accessors.count;
  for (PartBuild& b : builds) {
    b.first_byte = offset;
    b.first_view = view;
    b.first_accessor = accessor;
    offset += b.bytes.size();
    view += part_views(b).size();
    accessor += accessor_count(b);
  }
  buffer.base = offset;
  parallel.for_each(n, [&](std::size_t i) { part_text(scene, i, mesh_index[i], children[i + 1], builds[i]); });
  text.root += '{';
  put_key(text.root, "name", true);
  put_string(text.root, scene.root_name);
  if (!children[0].empty()) {
    put_key(text.root, "children");
    put_integers(text.root, children[0]);
  }
  text.root += '}';
  buffer.view_count = view;
  accessors.count = accessor;
  if (progress) progress(n, n);
  return text;
}

// The scenery's nodes and meshes as JSON text; its views and accessors go into the
// buffer's and the accessors' own lists, right after the parts'.
struct SceneryText {
  std::string nodes, meshes;
};

// Scenery k is node parts + 1 + k: no transform (its mesh is in world space), its
// primitives' materials and textures numbered after the parts' and the scenery
// before it, and extras that mark it and list the file's materials and images it
// owns, in its own order, so a reader gets the same Scenery back.
SceneryText add_scenery(const PartsScene& scene, BinaryBuffer& buffer, Accessors& accessors) {
  SceneryText text;
  long long mesh = 0;
  for (const Part& part : scene.parts) mesh += part.mesh.triangles.empty() ? 0 : 1;
  std::size_t material_base = scene.materials.size(), image_base = scene.images.size();
  for (const Scenery& scenery : scene.scenery) {
    PartBuild b;
    build_primitives(scenery.mesh, scenery.materials, b);
    for (Primitive& p : b.primitives) p.material += static_cast<int>(material_base);
    buffer.bytes.resize(align4(buffer.bytes.size()), 0);
    b.first_byte = buffer.size();
    b.first_view = buffer.view_count;
    b.first_accessor = accessors.count;
    buffer.bytes.insert(buffer.bytes.end(), b.bytes.begin(), b.bytes.end());
    const bool placed = !b.primitives.empty();
    if (placed) {
      place_part(scenery.name, b);
      const Scratch& s = scratch();
      if (!buffer.views.empty()) buffer.views += ',';
      buffer.views += s.views;
      buffer.view_count += part_views(b).size();
      if (!accessors.list.empty()) accessors.list += ',';
      accessors.list += s.accessors;
      accessors.count += accessor_count(b);
      if (!text.meshes.empty()) text.meshes += ',';
      text.meshes += s.mesh;
    }
    if (!text.nodes.empty()) text.nodes += ',';
    std::string& out = text.nodes;
    out += '{';
    put_key(out, "name", true);
    put_string(out, scenery.name);
    if (placed) {
      put_key(out, "mesh");
      put_integer(out, mesh++);
    }
    put_key(out, "extras");
    out += '{';
    put_key(out, "scenery", true);
    out += "true";
    std::vector<std::size_t> owned;
    for (std::size_t m = 0; m < scenery.materials.size(); ++m) owned.push_back(material_base + m);
    put_key(out, "materials");
    put_integers(out, owned);
    owned.clear();
    for (std::size_t i = 0; i < scenery.images.size(); ++i) owned.push_back(image_base + i);
    put_key(out, "images");
    put_integers(out, owned);
    out += "}}";
    material_base += scenery.materials.size();
    image_base += scenery.images.size();
  }
  return text;
}

// The parts' region of the buffer as pieces, one a part.
void part_bytes(const std::vector<PartBuild>& parts, BytePieces& out) {
  for (const PartBuild& b : parts) out.add(b.bytes.data(), b.bytes.size());
}

// ---------------------------------------------------------------------------------------
// Materials, images, asset.

// A material value outside [0, 1] is a validation error; clamping is the least surprise.
double unit_interval(double v) { return std::clamp(v, 0.0, 1.0); }

Json material_json(const Material& m) {
  Json pbr = Json::object();
  pbr["baseColorFactor"] = Json::array();
  for (double c : m.base_color) pbr["baseColorFactor"].push_back(unit_interval(c));
  if (m.base_color_image >= 0) pbr["baseColorTexture"] = Json{{"index", m.base_color_image}};
  pbr["metallicFactor"] = unit_interval(m.metallic);
  pbr["roughnessFactor"] = unit_interval(m.roughness);
  return Json{{"name", m.name},
              {"pbrMetallicRoughness", std::move(pbr)},
              {"doubleSided", m.double_sided}};
}

// Texture i samples image i; every image is embedded in the buffer: the parts',
// then each scenery's in turn.
void add_images(const PartsScene& scene, BinaryBuffer& buffer, Json& gltf) {
  std::vector<const Image*> all;
  for (const Image& image : scene.images) all.push_back(&image);
  for (const Scenery& scenery : scene.scenery)
    for (const Image& image : scenery.images) all.push_back(&image);
  if (all.empty()) return;
  Json images = Json::array(), textures = Json::array();
  for (std::size_t i = 0; i < all.size(); ++i) {
    const Image& image = *all[i];
    images.push_back(Json{{"name", image.name},
                          {"bufferView", buffer.add_view(image.bytes, 0)},
                          {"mimeType", image.mime_type}});
    textures.push_back(Json{{"sampler", 0}, {"source", i}});
  }
  gltf["textures"] = std::move(textures);
  gltf["samplers"] = Json::array({Json{{"magFilter", kLinear},
                                       {"minFilter", kLinearMipmapLinear},
                                       {"wrapS", kRepeat},
                                       {"wrapT", kRepeat}}});
  gltf["images"] = std::move(images);
}

// interior_material is written so a reader need not guess which material caps use.
Json asset_json(const PartsScene& scene, const std::string& tool) {
  const Provenance& made = scene.provenance;
  Json inputs = Json::array();
  for (const InputRecord& in : made.inputs) inputs.push_back(Json{{"role", in.role}, {"name", in.name}, {"hash", in.hash}});
  return Json{{"generator", "shardkit " + tool + " " + made.tool_version},
              {"version", "2.0"},
              {"extras", Json{{"tool_version", made.tool_version},
                              {"options", made.options},
                              {"inputs", std::move(inputs)},
                              {"interior_material", scene.interior_material}}}};
}

// ---------------------------------------------------------------------------------------
// Containers.

std::string base64(const std::vector<std::uint8_t>& bytes) {
  static constexpr char kDigits[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::size_t n = std::min<std::size_t>(3, bytes.size() - i);
    std::uint32_t v = std::uint32_t{bytes[i]} << 16;
    if (n > 1) v |= std::uint32_t{bytes[i + 1]} << 8;
    if (n > 2) v |= bytes[i + 2];
    for (std::size_t k = 0; k < 4; ++k) {
      out += k <= n ? kDigits[(v >> (18 - 6 * k)) & 63] : '=';
    }
  }
  return out;
}

void put_u32(std::uint8_t* out, std::size_t v) {
  for (int i = 0; i < 4; ++i) out[i] = static_cast<std::uint8_t>(v >> (8 * i));
}

// The GLB header and chunk headers, kept with the document they describe.
struct GlbHeads {
  std::uint8_t file[12], json[8], bin[8];
};

struct Document {
  Json skeleton;  PartsText parts;
  SceneryText scenery;
};

Result<Document> build_document(const PartsScene& scene, const std::string& tool, const DocumentExtension& extend,
                                BinaryBuffer& buffer, Accessors& accessors, const Progress& progress) {
  Document doc;
  Json& gltf = doc.skeleton;
  gltf = Json::object();
  gltf["asset"] = asset_json(scene, tool);
  gltf["scene"] = 0;
  gltf["scenes"] = Json::array({Json{{"nodes", Json::array({0})}}});
  Result<PartsText> parts = add_parts(scene, buffer, accessors, progress);
  if (!parts) return parts.error();
  doc.parts = std::move(*parts);
  doc.scenery = add_scenery(scene, buffer, accessors);
  Json materials = Json::array();
  for (const Material& m : scene.materials) materials.push_back(material_json(m));
  int image_base = static_cast<int>(scene.images.size());
  for (const Scenery& scenery : scene.scenery) {
    for (Material m : scenery.materials) {
      if (m.base_color_image >= 0) m.base_color_image += image_base;
      materials.push_back(material_json(m));
    }
    image_base += static_cast<int>(scenery.images.size());
  }
  if (!materials.empty()) gltf["materials"] = std::move(materials);
  add_images(scene, buffer, gltf);
  if (extend) {
    if (Status s = extend(gltf, buffer, accessors); !s) return s.error();
  }
  // Nodes an extension adds (camera rigs) go after the scenery's, spliced in with
  // them: the skeleton keeps no "nodes" of its own.
  if (gltf.contains("nodes")) {
    for (const Json& node : gltf["nodes"])
      doc.scenery.nodes += (doc.scenery.nodes.empty() ? "" : ",") + node.dump(-1, ' ', false, Json::error_handler_t::replace);
    gltf.erase("nodes");
  }
  // The buffer's length is a multiple of 4, so the GLB chunk carries no extra padding.
  buffer.bytes.resize((buffer.bytes.size() + 3) & ~std::size_t{3}, 0);
  return doc;
}

std::string dump(const Json& json, int indent) {
  // Names come from file names, which need not be UTF-8: replace bad bytes, don't throw.
  return json.dump(indent, ' ', false, Json::error_handler_t::replace);
}

// The skeleton's text with the big arrays spliced in before its closing brace, each
// array on one line (in the indented .gltf text too), as pieces into the document.
void document_pieces(const Document& doc, const BinaryBuffer& buffer, const Accessors& accessors, int indent,
                     const std::string& skeleton, BytePieces& out) {
  const bool pretty = indent >= 0;
  std::size_t close = skeleton.rfind('}');
  if (pretty && close > 0 && skeleton[close - 1] == '\n') --close;
  const std::vector<PartBuild>& parts = doc.parts.parts;
  const std::string_view whole(skeleton);
  out.add(whole.substr(0, close));
  // ,"key":[first, each part's, then the list's]; an empty array is left out.
  auto array = [&](std::string_view key, const std::string* first, auto part_text, std::string_view last) {
    bool any = (first && !first->empty()) || !last.empty();
    for (std::size_t i = 0; i < parts.size() && !any; ++i) any = !part_text(parts[i]).empty();
    if (!any) return;
    out.add(pretty ? std::string_view(",\n  \"") : std::string_view(",\""));
    out.add(key);
    out.add(pretty ? std::string_view("\": [") : std::string_view("\":["));
    bool started = false;
    auto add = [&](std::string_view items) {
      if (items.empty()) return;
      if (started) out.add(std::string_view(","));
      out.add(items);
      started = true;
    };
    if (first) add(*first);
    for (const PartBuild& b : parts) add(part_text(b));
    add(last);
    out.add(std::string_view("]"));
  };
  array("nodes", &doc.parts.root, [](const PartBuild& b) { return b.node(); }, doc.scenery.nodes);
  array("meshes", nullptr, [](const PartBuild& b) { return b.mesh(); }, doc.scenery.meshes);
  array("accessors", nullptr, [](const PartBuild& b) { return b.accessors(); }, accessors.list);
  array("bufferViews", nullptr, [](const PartBuild& b) { return b.views(); }, buffer.views);
  out.add(whole.substr(close));
}

// What an encoded document's pieces point into. Built in place on the heap and never
// moved, so the pieces stay valid for as long as the BytePieces holding it lives.
struct EncodedDocument {
  Document doc;
  BinaryBuffer buffer;
  Accessors accessors;
  std::string skeleton, text;
  GlbHeads heads;
};

// GLB: header, JSON chunk (space padded), BIN chunk (the parts' region, then the rest).
Result<BytePieces> glb_pieces(std::shared_ptr<EncodedDocument> e) {
  BytePieces json;
  document_pieces(e->doc, e->buffer, e->accessors, -1, e->skeleton, json);
  const std::size_t json_size = json.size(), bin_size = e->buffer.size();
  // Each chunk's length field and the header's total are 32-bit.
  constexpr std::size_t kLimit = std::numeric_limits<std::uint32_t>::max() - 64;
  if (json_size + bin_size > kLimit) return internal_error("scene is too large for a GLB file (4 GiB)");
  const std::size_t json_padded = align4(json_size);
  const std::size_t total = 12 + 8 + json_padded + (bin_size > 0 ? 8 + bin_size : 0);
  GlbHeads& h = e->heads;
  put_u32(h.file, 0x46546C67);  // "glTF"
  put_u32(h.file + 4, 2);
  put_u32(h.file + 8, total);
  put_u32(h.json, json_padded);
  put_u32(h.json + 4, 0x4E4F534A);
  put_u32(h.bin, bin_size);
  put_u32(h.bin + 4, 0x004E4942);
  BytePieces out;
  out.add(h.file, sizeof h.file);
  out.add(h.json, sizeof h.json);
  out.pieces.insert(out.pieces.end(), json.pieces.begin(), json.pieces.end());
  out.add(std::string_view("   ").substr(0, json_padded - json_size));
  if (bin_size > 0) {
    out.add(h.bin, sizeof h.bin);
    part_bytes(e->doc.parts.parts, out);
    out.add(e->buffer.bytes.data(), e->buffer.bytes.size());  // a multiple of 4 (build_document)
  }
  out.storage = std::move(e);
  return out;
}

// .gltf: the indented text, with the buffer embedded as base64.
BytePieces gltf_pieces(std::shared_ptr<EncodedDocument> e) {
  Json& gltf = e->doc.skeleton;
  if (e->buffer.size() > 0) {
    BytePieces bin;
    part_bytes(e->doc.parts.parts, bin);
    bin.add(e->buffer.bytes.data(), e->buffer.bytes.size());
    gltf["buffers"] = Json::array(
        {Json{{"byteLength", e->buffer.size()},
              {"uri", "data:application/octet-stream;base64," + base64(bin.joined())}}});
  }
  e->skeleton = dump(gltf, 2);
  BytePieces text;
  document_pieces(e->doc, e->buffer, e->accessors, 2, e->skeleton, text);
  const std::vector<std::uint8_t> joined = text.joined();
  e->text.assign(joined.begin(), joined.end());
  e->text += '\n';
  BytePieces out;
  out.add(e->text);
  out.storage = std::move(e);
  return out;
}

}  // namespace

Result<BytePieces> encode_document(const PartsScene& scene, GltfContainer container, const std::string& tool,
                                   const DocumentExtension& extend, const Progress& progress) {
  if (Status s = check_scene(scene); !s) return s.error();
  auto e = std::make_shared<EncodedDocument>();
  Result<Document> built = build_document(scene, tool, extend, e->buffer, e->accessors, progress);
  if (!built) return built.error();
  e->doc = std::move(*built);
  if (container == GltfContainer::Gltf) return gltf_pieces(std::move(e));
  if (e->buffer.size() > 0) e->doc.skeleton["buffers"] = Json::array({Json{{"byteLength", e->buffer.size()}}});
  e->skeleton = dump(e->doc.skeleton, -1);
  return glb_pieces(std::move(e));
}

GltfContainer container_for_path(const std::string& path) {
  return path != "-" && ends_with_ignoring_case(path, ".gltf") ? GltfContainer::Gltf : GltfContainer::Glb;
}

Result<std::vector<std::uint8_t>> joined(Result<BytePieces>&& bytes) {
  if (!bytes) return bytes.error();
  return bytes->joined();
}

Status write_encoded(const std::string& path, const Result<BytePieces>& bytes, OutputSet& outputs) {
  if (!bytes) {
    const std::string name = path == "-" ? "<stdout>" : path;
    return Error{bytes.error().kind, name + ": " + bytes.error().message};
  }
  return outputs.stage(path, bytes.value());
}

}  // namespace detail

Result<std::vector<std::uint8_t>> encode_parts_scene(const PartsScene& scene, GltfContainer container,
                                                     const Progress& progress) {
  return guard("", "encoding glTF",
               [&] { return detail::joined(detail::encode_document(scene, container, "fracture", nullptr, progress)); });
}

Status write_parts_scene(const PartsScene& scene, const std::string& path, OutputSet& outputs,
                         const Progress& progress) {
  return guard(path, "writing", [&] {
    const GltfContainer container = detail::container_for_path(path);
    return detail::write_encoded(path, guard("", "encoding glTF", [&] {
                                   return detail::encode_document(scene, container, "fracture", nullptr, progress);
                                 }),
                                 outputs);
  });
}

Status write_parts_scene(const PartsScene& scene, const std::string& path, const Progress& progress) {
  return write_alone([&](OutputSet& outputs) { return write_parts_scene(scene, path, outputs, progress); });
}

}  // namespace shardkit::io

namespace shardkit::io::detail {

void BinaryBuffer::append_view_text(std::string& out, std::size_t index, std::size_t offset, std::size_t size,
                                    int target) {
  if (!out.empty()) out += ',';
  (void)index;  // views are numbered by their place in the list
  out += "{\"buffer\":0,\"byteOffset\":";
  put_integer(out, static_cast<long long>(offset));
  out += ",\"byteLength\":";
  put_integer(out, static_cast<long long>(size));
  if (target != 0) {
    out += ",\"target\":";
    put_integer(out, target);
  }
  out += '}';
}

void Accessors::append_text(std::string& out, std::size_t index, int view, int component_type, std::size_t count,
                            const char* type, const double* bounds, int components) {
  if (!out.empty()) out += ',';
  (void)index;  // accessors are numbered by their place in the list
  out += "{\"bufferView\":";
  put_integer(out, view);
  out += ",\"componentType\":";
  put_integer(out, component_type);
  out += ",\"count\":";
  put_integer(out, static_cast<long long>(count));
  out += ",\"type\":\"";
  out += type;
  out += '"';
  if (bounds) {
    out += ",\"min\":";
    put_numbers(out, bounds, static_cast<std::size_t>(components));
    out += ",\"max\":";
    put_numbers(out, bounds + components, static_cast<std::size_t>(components));
  }
  out += '}';
}

int Accessors::add(int view, int component_type, std::size_t n, const char* type, const double* bounds,
                   int components) {
  append_text(list, count, view, component_type, n, type, bounds, components);
  return static_cast<int>(count++);
}

}  // namespace shardkit::io::detail
