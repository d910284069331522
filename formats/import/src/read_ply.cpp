// PLY: vertices (x y z, optional nx ny nz and u v / s t / texture_u texture_v),
// faces (vertex_indices or vertex_index lists, optional per-corner `texcoord` list)
// and triangle strips (`element tristrips`, -1 restarts). Every other element and
// property is read past. Polygons are fan-triangulated: right for the convex faces
// PLY files hold. Elements may come in any order, so the mesh is assembled last.
#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "mesh_builder.h"
#include "ply_format.h"
#include "readers.h"

namespace shardkit::io::detail {
namespace {

// Indices are 32-bit.
constexpr std::uint64_t kMaxVertices = std::uint64_t(1) << 32;

enum Role { X, Y, Z, NX, NY, NZ, U, V, kRoles };

int vertex_role(const std::string& name) {
  static const std::array<std::pair<const char*, int>, 12> roles = {{
      {"x", X}, {"y", Y}, {"z", Z}, {"nx", NX}, {"ny", NY}, {"nz", NZ},
      {"u", U}, {"v", V}, {"s", U}, {"t", V}, {"texture_u", U}, {"texture_v", V}}};
  for (const auto& [n, role] : roles) {
    if (name == n) return role;
  }
  if (name == "texture_s") return U;
  if (name == "texture_t") return V;
  return -1;
}

class PlyReader {
 public:
  PlyReader(const Source& source, const PlyHeader& header)
      : source_(source), header_(header), values_(source.bytes, header) {
    for (const PlyElement& e : header.elements) {
      if (e.name == "vertex") vertex_count_ = e.count;
    }
    if (vertex_count_ > kMaxVertices) vertex_count_ = kMaxVertices;  // reading fails before
  }

  Result<Model> read() {
    for (const PlyElement& element : header_.elements) {
      if (!read_element(element)) return file_error(source_, error_);
    }
    return assemble();
  }

 private:
  bool read_element(const PlyElement& e) {
    if (e.name == "vertex") return read_vertices(e);
    if (e.name == "face") return read_faces(e);
    if (e.name == "tristrips") return read_strips(e);
    for (std::uint64_t i = 0; i < e.count; ++i) {
      for (const PlyProperty& p : e.properties) {
        if (!values_.skip(p)) return fail(e);
      }
    }
    return true;
  }

  bool read_vertices(const PlyElement& e) {
    std::vector<int> roles;
    std::array<bool, kRoles> present{};
    for (const PlyProperty& p : e.properties) {
      roles.push_back(p.is_list ? -1 : vertex_role(p.name));
      if (roles.back() >= 0) present[roles.back()] = true;
    }
    has_normals_ = present[NX] && present[NY] && present[NZ];
    has_uvs_ = present[U] && present[V];
    // A lying header must not allocate more than the file could hold.
    positions_.reserve(std::min<std::uint64_t>(e.count, source_.bytes.size() / 3));
    for (std::uint64_t i = 0; i < e.count; ++i) {
      std::array<double, kRoles> v{};
      for (std::size_t k = 0; k < roles.size(); ++k) {
        const PlyProperty& p = e.properties[k];
        bool ok = roles[k] < 0 ? values_.skip(p) : values_.read(p.type, v[roles[k]]);
        if (!ok) return fail(e);
      }
      positions_.push_back({v[X], v[Y], v[Z]});
      if (has_normals_) normals_.push_back({v[NX], v[NY], v[NZ]});
      if (has_uvs_) uvs_.push_back(flip_v({v[U], v[V]}));
    }
    return true;
  }

  bool read_faces(const PlyElement& e) {
    std::vector<std::uint32_t> polygon;
    std::vector<Vec2> corner_uvs;
    for (std::uint64_t i = 0; i < e.count; ++i) {
      polygon.clear();
      corner_uvs.clear();
      for (const PlyProperty& p : e.properties) {
        bool ok = true;
        if (p.is_list && (p.name == "vertex_indices" || p.name == "vertex_index")) {
          ok = read_indices(e, p, polygon, false);
        } else if (p.is_list && p.name == "texcoord") {
          ok = read_corner_uvs(e, p, corner_uvs);
        } else {
          ok = values_.skip(p) || fail(e);
        }
        if (!ok) return false;
      }
      add_polygon(polygon, corner_uvs);
    }
    return true;
  }

  bool read_strips(const PlyElement& e) {
    std::vector<std::uint32_t> strip;
    for (std::uint64_t i = 0; i < e.count; ++i) {
      for (const PlyProperty& p : e.properties) {
        bool ok = p.is_list && p.name == "vertex_indices" ? read_indices(e, p, strip, true)
                                                          : values_.skip(p) || fail(e);
        if (!ok) return false;
      }
    }
    return true;
  }

  // A list of vertex indices; in strips, -1 ends one strip and starts the next.
  bool read_indices(const PlyElement& e, const PlyProperty& p, std::vector<std::uint32_t>& out,
                    bool strips) {
    std::uint64_t count = 0;
    if (!values_.read_list_length(p, count)) return fail(e);
    for (std::uint64_t k = 0; k < count; ++k) {
      double index = 0;
      if (!values_.read(p.type, index)) return fail(e);
      if (strips && index == -1) {
        add_strip(out);
        out.clear();
        continue;
      }
      if (!(index >= 0 && index < static_cast<double>(vertex_count_))) {
        error_ = "vertex index " + number_text(index) +
                 " out of range (" + std::to_string(vertex_count_) + " vertices) in element " +
                 e.name;
        return false;
      }
      out.push_back(static_cast<std::uint32_t>(index));
    }
    if (strips) {
      add_strip(out);
      out.clear();
    }
    return true;
  }

  bool read_corner_uvs(const PlyElement& e, const PlyProperty& p, std::vector<Vec2>& out) {
    std::uint64_t n = 0;
    if (!values_.read_list_length(p, n)) return fail(e);
    double s = 0;
    for (std::uint64_t k = 0; k < n; ++k) {
      double value = 0;
      if (!values_.read(p.type, value)) return fail(e);
      if (k % 2 == 0) s = value;
      else out.push_back(flip_v({s, value}));
    }
    return true;
  }

  void add_polygon(const std::vector<std::uint32_t>& polygon, const std::vector<Vec2>& uvs) {
    bool corner_uvs = uvs.size() == polygon.size();  // anything else: not usable
    for (std::size_t k = 1; k + 1 < polygon.size(); ++k) {
      triangles_.push_back({polygon[0], polygon[k], polygon[k + 1]});
      if (corner_uvs && !any_face_uvs_) {  // the arrays start with the first face that has them
        any_face_uvs_ = true;
        face_uvs_.resize(3 * (triangles_.size() - 1));
        face_uv_given_.resize(triangles_.size() - 1, 0);
      }
      if (any_face_uvs_) {
        face_uv_given_.push_back(corner_uvs ? 1 : 0);
        for (std::size_t c : {std::size_t(0), k, k + 1}) {
          face_uvs_.push_back(corner_uvs ? uvs[c] : Vec2{});
        }
      }
    }
  }

  // Triangle i of a strip is (s[i], s[i+1], s[i+2]) with the first two swapped on odd
  // i, so every triangle keeps the first one's orientation (the glTF/OpenGL rule).
  // Zero-area joints (a repeated vertex) are kept like any degenerate face: readers
  // drop nothing, and the library decides.
  void add_strip(const std::vector<std::uint32_t>& s) {
    for (std::size_t i = 0; i + 2 < s.size(); ++i) {
      Tri tri = i % 2 == 0 ? Tri{s[i], s[i + 1], s[i + 2]} : Tri{s[i], s[i + 2], s[i + 1]};
      add_polygon({tri[0], tri[1], tri[2]}, {});
    }
  }

  Result<Model> assemble() {
    MeshBuilder builder;
    builder.reserve(positions_.size(), triangles_.size());
    for (const Vec3& p : positions_) builder.add_position(p);
    for (std::size_t t = 0; t < triangles_.size(); ++t) {
      const Tri& tri = triangles_[t];
      CornerNormals n;
      CornerUvs uv;
      bool face_uv = t < face_uv_given_.size() && face_uv_given_[t];
      for (int c = 0; c < 3; ++c) {
        if (has_normals_) n[c] = normals_[tri[c]];
        if (face_uv) uv[c] = face_uvs_[3 * t + c];
        else if (has_uvs_) uv[c] = uvs_[tri[c]];
      }
      builder.add_triangle(tri, 0, has_normals_ ? &n : nullptr,
                           face_uv || has_uvs_ ? &uv : nullptr);
    }
    Model model;
    model.mesh = builder.finish();
    add_default_material(model);
    return model;
  }

  bool fail(const PlyElement& e) {
    error_ = values_.failure() + " in element " + e.name;
    return false;
  }

  const Source& source_;
  const PlyHeader& header_;
  PlyValues values_;
  std::uint64_t vertex_count_ = 0;
  bool has_normals_ = false, has_uvs_ = false;
  std::vector<Vec3> positions_, normals_;
  std::vector<Vec2> uvs_;
  std::vector<Tri> triangles_;
  bool any_face_uvs_ = false;
  std::vector<Vec2> face_uvs_;            // 3 per triangle once any face had corner UVs
  std::vector<std::uint8_t> face_uv_given_;
  std::string error_;
};

}  // namespace

Result<Model> read_ply(const Source& source) {
  PlyHeader header;
  std::string error;
  if (!parse_ply_header(source.bytes, header, error)) return file_error(source, error);
  return PlyReader(source, header).read();
}

}  // namespace shardkit::io::detail
