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

Status check_finite(double v, const std::string& what) {
  if (std::isfinite(v)) return {};
  return internal_error(what + " is not finite");
}

Status check_finite(const double* v, std::size_t n, const std::string& what) {
  for (std::size_t i = 0; i < n; ++i) {
    if (Status s = check_finite(v[i], what); !s) return s;
  }
  return {};
}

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
  if (Status s = check_finite(scalars.data(), 3, n + ": volume, area or mass"); !s) return s;
  if (Status s = check_finite(part.inertia.data(), 9, n + ": inertia"); !s) return s;
  for (const Vec3& v : {part.centre_of_mass, part.bbox_min, part.bbox_max}) {
    if (!is_finite(v)) return internal_error(n + ": centre of mass or bounding box is not finite");
  }
  for (const auto& plane : part.planes) {
    if (Status s = check_finite(plane.data(), 4, n + ": cut plane"); !s) return s;
  }
  return check_mesh(part.mesh, material_count, n);
}

Status check_scene(const PartsScene& scene) {
  for (const Material& m : scene.materials) {
    const std::string what = "material '" + m.name + "'";
    if (Status s = check_finite(m.base_color.data(), 4, what + ": base colour"); !s) return s;
    if (Status s = check_finite(m.metallic, what + ": metallic"); !s) return s;
    if (Status s = check_finite(m.roughness, what + ": roughness"); !s) return s;
    if (m.base_color_image >= static_cast<int>(scene.images.size())) {
      return internal_error(what + ": image index out of range");
    }
  }
  for (const Image& image : scene.images) {
    if (image.bytes.empty()) return internal_error("image '" + image.name + "' has no bytes");
    if (image.mime_type != "image/png" && image.mime_type != "image/jpeg") {
      return internal_error("image '" + image.name + "' has MIME type '" + image.mime_type +
                            "', not image/png or image/jpeg");
    }
  }
  // Parts are checked in parallel; the first failing part (in order) is reported.
  std::vector<Status> parts(scene.parts.size());
  Parallel().for_each(scene.parts.size(), [&](std::size_t i) { parts[i] = check_part(scene.parts[i], scene.materials.size()); });
  for (Status& s : parts)
    if (!s) return s;
  return {};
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

std::vector<std::array<float, 3>> corner_normals(const Mesh& mesh) {
  std::vector<std::array<float, 3>> out(mesh.corner_normals.size());
  for (std::size_t c = 0; c < out.size(); ++c) {
    if (!unit_float(mesh.corner_normals[c], out[c])) out[c] = face_normal(mesh, c / 3);
  }
  return out;
}

// ---------------------------------------------------------------------------------------
// Primitive vertices: corners de-duplicated on (position index, normal bits, uv bits).
// Corners are bucketed by position index (a counting sort, linear time) and matched
// within each bucket, so nothing depends on a hash or container iteration order.
// Vertices are numbered in order of first use, so the index buffer reads front to back.

using CornerAttributes = std::array<std::uint32_t, 5>;  // normal bits, then uv bits

struct PrimitiveArrays {
  std::vector<float> positions, normals, uvs;
  std::vector<std::uint32_t> indices;
  std::size_t vertex_count = 0;
};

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

std::vector<CornerAttributes> corner_attributes(const CornerData& data,
                                                const std::vector<std::uint32_t>& triangles) {
  std::vector<CornerAttributes> out(3 * triangles.size(), CornerAttributes{});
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
  return out;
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

// group[k] for every corner of the primitive: equal labels exactly for equal keys.
std::vector<std::uint32_t> corner_groups(const CornerData& data,
                                         const std::vector<std::uint32_t>& triangles) {
  const std::vector<CornerAttributes> attrs = corner_attributes(data, triangles);
  const std::size_t n = attrs.size();
  // Counting sort of the corners by position index: bucket p is order[start[p], start[p+1]).
  std::vector<std::uint32_t> start(data.mesh.positions.size() + 1, 0);
  for (std::size_t k = 0; k < n; ++k) ++start[corner_position(data.mesh, triangles, k) + 1];
  for (std::size_t p = 1; p < start.size(); ++p) start[p] += start[p - 1];
  std::vector<std::uint32_t> order(n), fill(start.begin(), start.end() - 1);
  for (std::size_t k = 0; k < n; ++k) {
    order[fill[corner_position(data.mesh, triangles, k)]++] = static_cast<std::uint32_t>(k);
  }
  std::vector<std::uint32_t> group(n);
  for (std::size_t p = 0; p + 1 < start.size(); ++p) {
    match_bucket(order.data() + start[p], order.data() + start[p + 1], attrs, group);
  }
  return group;
}

void append_vertex(const CornerData& data, std::size_t c, std::uint32_t position,
                   PrimitiveArrays& out) {
  const Vec3 p = data.mesh.positions[position];
  out.positions.insert(out.positions.end(),
                       {static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z)});
  if (!data.normals.empty()) {
    out.normals.insert(out.normals.end(), data.normals[c].begin(), data.normals[c].end());
  }
  if (data.write_uvs) {
    const auto uv = corner_uv(data, c);
    out.uvs.insert(out.uvs.end(), uv.begin(), uv.end());
  }
  ++out.vertex_count;
}

// `triangles` are indices into data.mesh.triangles, all of one material.
PrimitiveArrays build_primitive(const CornerData& data,
                                const std::vector<std::uint32_t>& triangles) {
  const std::vector<std::uint32_t> group = corner_groups(data, triangles);
  constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::uint32_t> vertex_of(group.size(), kNone);  // indexed by group label
  PrimitiveArrays out;
  out.indices.resize(group.size());
  for (std::size_t k = 0; k < group.size(); ++k) {
    std::uint32_t& v = vertex_of[group[k]];
    if (v == kNone) {
      v = static_cast<std::uint32_t>(out.vertex_count);
      append_vertex(data, mesh_corner(triangles, k), corner_position(data.mesh, triangles, k), out);
    }
    out.indices[k] = v;
  }
  return out;
}

// ---------------------------------------------------------------------------------------
// Parts as JSON text and buffer bytes. Each part is built in two parallel passes: its
// primitives (vertex de-duplication), then, once a sequential prefix sum has placed
// every part's views and accessors, its bytes, views, accessors, mesh and node text.
// Every part writes only its own slots, so the bytes do not depend on the thread count.

// One bufferView's worth of a primitive: its bytes and its target.
struct ViewBlob {
  const void* data;
  std::size_t size;
  int target;
};

struct PartBuild {
  std::vector<PrimitiveArrays> primitives;
  std::vector<int> materials;          // of each primitive
  std::vector<std::uint16_t> narrow;   // UNSIGNED_SHORT indices of all primitives, in order
  std::size_t first_view = 0, first_accessor = 0, first_byte = 0;
  std::string node, mesh, view_text, accessor_text;
};

std::size_t align4(std::size_t n) { return (n + 3) & ~std::size_t{3}; }

// Below 65536 vertices no index reaches 65535, UNSIGNED_SHORT's primitive-restart value.
bool narrow_indices(const PrimitiveArrays& p) { return p.vertex_count < 65536; }

// One primitive per material used, in ascending material index: the interior material
// is the scene's last, so cap primitives come last.
void build_primitives(const Part& part, const PartsScene& scene, PartBuild& out) {
  const Mesh& mesh = part.mesh;
  std::vector<std::vector<std::uint32_t>> by_material(scene.materials.size());
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    by_material[mesh.triangle_material[t]].push_back(static_cast<std::uint32_t>(t));
  }
  const auto normals = corner_normals(mesh);
  for (std::size_t m = 0; m < by_material.size(); ++m) {
    if (by_material[m].empty()) continue;
    // A texture without TEXCOORD_0 is a validation error, so such a primitive gets
    // (0, 0) texture coordinates when the mesh has none.
    const bool textured = scene.materials[m].base_color_image >= 0;
    const CornerData data{mesh, normals, mesh.has_uvs() || textured};
    out.primitives.push_back(build_primitive(data, by_material[m]));
    out.materials.push_back(static_cast<int>(m));
  }
  for (const PrimitiveArrays& p : out.primitives)
    if (narrow_indices(p)) out.narrow.insert(out.narrow.end(), p.indices.begin(), p.indices.end());
}

// The views of a part's primitives in buffer order: POSITION, NORMAL, TEXCOORD_0,
// indices for each.
std::vector<ViewBlob> part_views(const PartBuild& b) {
  std::vector<ViewBlob> views;
  std::size_t narrow_at = 0;
  for (const PrimitiveArrays& p : b.primitives) {
    views.push_back({p.positions.data(), p.positions.size() * sizeof(float), kArrayBuffer});
    if (!p.normals.empty()) views.push_back({p.normals.data(), p.normals.size() * sizeof(float), kArrayBuffer});
    if (!p.uvs.empty()) views.push_back({p.uvs.data(), p.uvs.size() * sizeof(float), kArrayBuffer});
    if (narrow_indices(p)) {
      views.push_back({b.narrow.data() + narrow_at, p.indices.size() * sizeof(std::uint16_t), kElementArrayBuffer});
      narrow_at += p.indices.size();
    } else {
      views.push_back({p.indices.data(), p.indices.size() * sizeof(std::uint32_t), kElementArrayBuffer});
    }
  }
  return views;
}

// POSITION needs min and max (the spec requires them), taken from the floats written.
std::array<double, 6> float_bounds(const std::vector<float>& xyz) {
  std::array<float, 6> b{xyz[0], xyz[1], xyz[2], xyz[0], xyz[1], xyz[2]};
  for (std::size_t i = 3; i < xyz.size(); ++i) {
    b[i % 3] = std::min(b[i % 3], xyz[i]);
    b[3 + i % 3] = std::max(b[3 + i % 3], xyz[i]);
  }
  std::array<double, 6> out;
  for (int k = 0; k < 6; ++k) out[k] = b[k];
  return out;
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

// The part's views (bytes copied into place), accessors and mesh, at the indices the
// prefix sum gave it.
void place_part(const Part& part, PartBuild& b, std::vector<std::uint8_t>& bytes) {
  std::size_t offset = b.first_byte, view = b.first_view;
  for (const ViewBlob& v : part_views(b)) {
    offset = align4(offset);
    BinaryBuffer::append_view_text(b.view_text, view++, offset, v.size, v.target);
    std::memcpy(bytes.data() + offset, v.data, v.size);
    offset += v.size;
  }
  std::size_t accessor = b.first_accessor;
  view = b.first_view;
  auto add = [&](const char* key, int component, std::size_t count, const char* type, const double* bounds) {
    if (key) {
      put_string(b.mesh, key);
      b.mesh += ':';
    }
    Accessors::append_text(b.accessor_text, accessor, static_cast<int>(view++), component, count, type, bounds,
                           bounds ? 3 : 0);
    put_integer(b.mesh, static_cast<long long>(accessor++));
  };
  b.mesh += '{';
  put_key(b.mesh, "name", true);
  put_string(b.mesh, part.name);
  b.mesh += ",\"primitives\":[";
  for (std::size_t k = 0; k < b.primitives.size(); ++k) {
    const PrimitiveArrays& p = b.primitives[k];
    const std::array<double, 6> bounds = float_bounds(p.positions);
    if (k > 0) b.mesh += ',';
    b.mesh += "{\"attributes\":{";
    add("POSITION", kFloat, p.vertex_count, "VEC3", bounds.data());
    if (!p.normals.empty()) {
      b.mesh += ',';
      add("NORMAL", kFloat, p.vertex_count, "VEC3", nullptr);
    }
    if (!p.uvs.empty()) {
      b.mesh += ',';
      add("TEXCOORD_0", kFloat, p.vertex_count, "VEC2", nullptr);
    }
    b.mesh += "},\"indices\":";
    add(nullptr, narrow_indices(p) ? kUnsignedShort : kUnsignedInt, p.indices.size(), "SCALAR", nullptr);
    b.mesh += ",\"material\":";
    put_integer(b.mesh, b.materials[k]);
    b.mesh += ",\"mode\":";
    put_integer(b.mesh, kTriangles);
    b.mesh += '}';
  }
  b.mesh += "]}";
}

std::size_t accessor_count(const PartBuild& b) {
  std::size_t n = 0;
  for (const PrimitiveArrays& p : b.primitives) n += 2 + !p.normals.empty() + !p.uvs.empty();
  return n;
}


// Every part's data placed in the buffer, with its node, mesh, views and accessors as
// JSON text (kept per part, so the document is copied together only once). Views and
// accessors added later (images, extensions) follow them in the buffer's and the
// accessors' own lists.
struct PartsText {
  std::string root;               // node 0
  std::vector<PartBuild> parts;   // node, mesh, view and accessor text of each part
};

PartsText add_parts(const PartsScene& scene, BinaryBuffer& buffer, Accessors& accessors, const Progress& progress) {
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
  parallel.for_each(n, [&](std::size_t i) {
    build_primitives(scene.parts[i], scene, builds[i]);
    put_node(builds[i].node, scene, i, mesh_index[i], children[i + 1]);
  });
  if (progress) progress(n / 2, n);
  std::size_t offset = buffer.bytes.size(), view = buffer.view_count, accessor = accessors.count;
  for (PartBuild& b : builds) {
    b.first_byte = offset;
    b.first_view = view;
    b.first_accessor = accessor;
    const std::vector<ViewBlob> views = part_views(b);
    for (const ViewBlob& v : views) offset = align4(offset) + v.size;
    view += views.size();
    accessor += accessor_count(b);
  }
  buffer.bytes.resize(offset, 0);
  parallel.for_each(n, [&](std::size_t i) {
    if (!builds[i].primitives.empty()) place_part(scene.parts[i], builds[i], buffer.bytes);
    builds[i].primitives = {};  // the bytes are in the buffer now
    builds[i].narrow = {};
  });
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

// Texture i samples image i; every image is embedded in the buffer.
void add_images(const PartsScene& scene, BinaryBuffer& buffer, Json& gltf) {
  if (scene.images.empty()) return;
  Json images = Json::array(), textures = Json::array();
  for (std::size_t i = 0; i < scene.images.size(); ++i) {
    const Image& image = scene.images[i];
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

void put_u32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}

void put_chunk(std::vector<std::uint8_t>& out, std::uint32_t type, const std::uint8_t* data,
               std::size_t size, std::uint8_t pad) {
  const std::size_t padded = (size + 3) & ~std::size_t{3};
  put_u32(out, static_cast<std::uint32_t>(padded));
  put_u32(out, type);
  out.insert(out.end(), data, data + size);
  out.resize(out.size() + (padded - size), pad);
}

Result<std::vector<std::uint8_t>> glb(const std::string& json,
                                      const std::vector<std::uint8_t>& bin) {
  // Each chunk's length field and the header's total are 32-bit.
  constexpr std::size_t kLimit = std::numeric_limits<std::uint32_t>::max() - 64;
  if (json.size() + bin.size() > kLimit) {
    return internal_error("scene is too large for a GLB file (4 GiB)");
  }
  std::vector<std::uint8_t> out;
  out.reserve(12 + 8 + json.size() + 3 + 8 + bin.size() + 3);
  put_u32(out, 0x46546C67);  // "glTF"
  put_u32(out, 2);
  put_u32(out, 0);           // total length, patched below
  put_chunk(out, 0x4E4F534A, reinterpret_cast<const std::uint8_t*>(json.data()), json.size(), ' ');
  if (!bin.empty()) put_chunk(out, 0x004E4942, bin.data(), bin.size(), 0);
  const auto total = static_cast<std::uint32_t>(out.size());
  for (int i = 0; i < 4; ++i) out[8 + i] = static_cast<std::uint8_t>(total >> (8 * i));
  return out;
}

struct Document {
  Json skeleton;  PartsText parts;
};

Result<Document> build_document(const PartsScene& scene, const std::string& tool, const DocumentExtension& extend,
                                BinaryBuffer& buffer, Accessors& accessors, const Progress& progress) {
  Document doc;
  Json& gltf = doc.skeleton;
  gltf = Json::object();
  gltf["asset"] = asset_json(scene, tool);
  gltf["scene"] = 0;
  gltf["scenes"] = Json::array({Json{{"nodes", Json::array({0})}}});
  doc.parts = add_parts(scene, buffer, accessors, progress);
  if (!scene.materials.empty()) {
    Json materials = Json::array();
    for (const Material& m : scene.materials) materials.push_back(material_json(m));
    gltf["materials"] = std::move(materials);
  }
  add_images(scene, buffer, gltf);
  if (extend) {
    if (Status s = extend(gltf, buffer, accessors); !s) return s.error();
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
// array on one line (in the indented .gltf text too).
std::string document_text(const Document& doc, const BinaryBuffer& buffer, const Accessors& accessors, int indent) {
  const std::string skeleton = dump(doc.skeleton, indent);
  const bool pretty = indent >= 0;
  std::size_t close = skeleton.rfind('}');
  if (pretty && close > 0 && skeleton[close - 1] == '\n') --close;
  const std::vector<PartBuild>& parts = doc.parts.parts;
  std::size_t size = skeleton.size() + doc.parts.root.size() + buffer.views.size() + accessors.list.size() + 256;
  for (const PartBuild& b : parts) size += b.node.size() + b.mesh.size() + b.view_text.size() + b.accessor_text.size() + 4;
  std::string text;
  text.reserve(size);
  text.append(skeleton, 0, close);
  // ,"key":[first, each part's, then the list's]
  auto array = [&](const char* key, const std::string* first, auto part_text, const std::string& last) {
    const std::size_t start = text.size();
    text += pretty ? ",\n  \"" : ",\"";
    text += key;
    text += pretty ? "\": [" : "\":[";
    const std::size_t empty = text.size();
    auto add = [&](const std::string& items) {
      if (items.empty()) return;
      if (text.size() != empty) text += ',';
      text += items;
    };
    if (first) add(*first);
    for (const PartBuild& b : parts) add(part_text(b));
    add(last);
    if (text.size() == empty) text.resize(start);  // an empty array is left out
    else text += ']';
  };
  const std::string none;
  array("nodes", &doc.parts.root, [](const PartBuild& b) -> const std::string& { return b.node; }, none);
  array("meshes", nullptr, [](const PartBuild& b) -> const std::string& { return b.mesh; }, none);
  array("accessors", nullptr, [](const PartBuild& b) -> const std::string& { return b.accessor_text; }, accessors.list);
  array("bufferViews", nullptr, [](const PartBuild& b) -> const std::string& { return b.view_text; }, buffer.views);
  text.append(skeleton, close, std::string::npos);
  return text;
}

}  // namespace

Result<std::vector<std::uint8_t>> encode_document(const PartsScene& scene,
                                                  GltfContainer container,
                                                  const std::string& tool,
                                                  const DocumentExtension& extend,
                                                  const Progress& progress) {
  if (Status s = check_scene(scene); !s) return s.error();
  BinaryBuffer buffer;
  Accessors accessors;
  Result<Document> built = build_document(scene, tool, extend, buffer, accessors, progress);
  if (!built) return built.error();
  Json& gltf = built->skeleton;
  if (container == GltfContainer::Glb) {
    if (!buffer.bytes.empty()) {
      gltf["buffers"] = Json::array({Json{{"byteLength", buffer.bytes.size()}}});
    }
    return glb(document_text(*built, buffer, accessors, -1), buffer.bytes);
  }
  if (!buffer.bytes.empty()) {
    gltf["buffers"] = Json::array(
        {Json{{"byteLength", buffer.bytes.size()},
              {"uri", "data:application/octet-stream;base64," + base64(buffer.bytes)}}});
  }
  const std::string text = document_text(*built, buffer, accessors, 2) + "\n";
  return std::vector<std::uint8_t>(text.begin(), text.end());
}

GltfContainer container_for_path(const std::string& path) {
  return path != "-" && ends_with_ignoring_case(path, ".gltf") ? GltfContainer::Gltf : GltfContainer::Glb;
}

Status write_encoded(const std::string& path, const Result<std::vector<std::uint8_t>>& bytes, OutputSet& outputs) {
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
               [&] { return detail::encode_document(scene, container, "fracture", nullptr, progress); });
}

Status write_parts_scene(const PartsScene& scene, const std::string& path, OutputSet& outputs,
                         const Progress& progress) {
  return guard(path, "writing", [&] {
    return detail::write_encoded(path, encode_parts_scene(scene, detail::container_for_path(path), progress), outputs);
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
