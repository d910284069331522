// Wavefront OBJ through tinyobjloader (double build), with its MTL libraries.
// Polygons are fan-triangulated here rather than by tinyobjloader, so triangle
// order and count follow the file (fans suit the convex faces OBJ files hold).
// A missing MTL file or texture is a warning: the geometry is still usable.
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>

#include <tiny_obj_loader.h>

#include "image_bytes.h"
#include "shardkit/io/read_file.h"
#include "mesh_builder.h"
#include "readers.h"
#include "text_scan.h"

namespace shardkit::io::detail {
namespace {

// Loads `mtllib` files from beside the OBJ and remembers each material's directory,
// which is where its texture names are resolved.
class MtlReader : public tinyobj::MaterialReader {
 public:
  MtlReader(const Source& source, std::vector<std::string>& warnings,
            std::vector<std::string>& material_dirs)
      : source_(source), warnings_(warnings), material_dirs_(material_dirs) {}

  bool operator()(const std::string& name, std::vector<tinyobj::material_t>* materials,
                  std::map<std::string, int>* by_name, std::string* warn,
                  std::string* err) override {
    std::filesystem::path path = std::filesystem::path(source_.base_dir) / name;
    std::vector<std::uint8_t> bytes;
    std::string why;
    if (!read_whole_file(path.string(), bytes, why)) {
      warnings_.push_back(source_.name + ": material library " + name + " not read (" + why +
                          "); using the default material");
      missing_library_ = true;
      return true;  // a missing MTL is not fatal
    }
    std::istringstream in(std::string(bytes.begin(), bytes.end()));
    tinyobj::LoadMtl(by_name, materials, &in, warn, err);
    material_dirs_.resize(materials->size(), path.parent_path().string());
    return true;
  }

  bool missing_library() const { return missing_library_; }

 private:
  const Source& source_;
  std::vector<std::string>& warnings_;
  std::vector<std::string>& material_dirs_;
  bool missing_library_ = false;
};

class ObjReader {
 public:
  explicit ObjReader(const Source& source) : source_(source) {}

  Result<Model> read() {
    std::string warn, err;
    MtlReader mtl(source_, model_.warnings, material_dirs_);
    std::istringstream in(std::string(source_.bytes.begin(), source_.bytes.end()));
    bool ok = tinyobj::LoadObj(&attrib_, &shapes_, &materials_, &warn, &err, &in, &mtl,
                               /*triangulate=*/false, /*default_vcols_fallback=*/false);
    if (!ok) return file_error(source_, one_line(err.empty() ? "cannot parse OBJ" : err));
    restore_non_finite();
    add_library_warnings(warn, mtl.missing_library());
    convert_materials();
    if (!add_faces()) return file_error(source_, error_);
    model_.mesh = builder_.finish();
    return std::move(model_);
  }

 private:
  // tinyobjloader reads "nan" and "inf" as 0, which would hide a broken file behind
  // a plausible mesh. Put them back so the library rejects the mesh by name.
  void restore_non_finite() {
    const char* begin = reinterpret_cast<const char*>(source_.bytes.data());
    TextCursor text(begin, begin + source_.bytes.size());
    std::size_t vertex = 0;
    while (!text.at_end()) {
      TextCursor line(text.line());
      if (line.token() != "v") continue;
      for (int k = 0; k < 3; ++k) {
        double value;
        std::size_t at = 3 * vertex + k;
        if (to_double(line.token(), value) && !std::isfinite(value) && at < attrib_.vertices.size())
          attrib_.vertices[at] = value;
      }
      ++vertex;
    }
  }

  static std::string one_line(std::string text) {
    while (!text.empty() && (text.back() == '\n' || text.back() == '.')) text.pop_back();
    for (char& c : text) {
      if (c == '\n') c = ' ';
    }
    return text;
  }

  // tinyobjloader's own warnings, one per line. With a library missing, its "material
  // not found" lines only repeat that.
  void add_library_warnings(const std::string& warn, bool missing_library) {
    std::istringstream lines(warn);
    for (std::string line; std::getline(lines, line);) {
      if (line.empty() || line == ".") continue;
      if (missing_library && line.find("not found in .mtl") != std::string::npos) continue;
      model_.warnings.push_back(source_.name + ": " + line);
    }
  }

  void convert_materials() {
    for (std::size_t i = 0; i < materials_.size(); ++i) {
      const tinyobj::material_t& m = materials_[i];
      Material out;
      out.name = m.name;
      out.base_color = {m.diffuse[0], m.diffuse[1], m.diffuse[2], m.dissolve};  // d, or 1 - Tr
      out.metallic = m.metallic;
      // tinyobjloader reports an absent Pr as 0; MTL files without PBR terms are
      // meant as rough diffuse surfaces, so keep roughness 1 unless Pr is given.
      out.roughness = m.roughness > 0 ? m.roughness : 1.0;
      if (!m.diffuse_texname.empty()) out.base_color_image = load_texture(i, m.diffuse_texname);
      model_.materials.push_back(out);
    }
  }

  int load_texture(std::size_t material, const std::string& name) {
    std::string dir = material < material_dirs_.size() ? material_dirs_[material] : source_.base_dir;
    std::string path = (std::filesystem::path(dir) / name).string();
    auto known = image_by_path_.find(path);
    if (known != image_by_path_.end()) return known->second;
    Image image;
    std::string why;
    if (!read_whole_file(path, image.bytes, why)) {
      model_.warnings.push_back(source_.name + ": texture " + name + " not read (" + why + ")");
      return image_by_path_[path] = -1;
    }
    image.mime_type = image_mime_type(image.bytes);
    if (image.mime_type.empty()) {
      model_.warnings.push_back(source_.name + ": texture " + name +
                                " is neither PNG nor JPEG; not kept");
      return image_by_path_[path] = -1;
    }
    image.name = std::filesystem::path(name).stem().string();
    model_.images.push_back(std::move(image));
    return image_by_path_[path] = static_cast<int>(model_.images.size() - 1);
  }

  std::uint32_t material_for(int id) {
    if (id >= 0 && std::size_t(id) < materials_.size()) return static_cast<std::uint32_t>(id);
    if (default_material_ < 0) default_material_ = static_cast<int>(add_default_material(model_));
    return static_cast<std::uint32_t>(default_material_);
  }

  bool add_faces() {
    std::size_t nv = attrib_.vertices.size() / 3;
    for (std::size_t i = 0; i < nv; ++i) {
      builder_.add_position({attrib_.vertices[3 * i], attrib_.vertices[3 * i + 1],
                             attrib_.vertices[3 * i + 2]});
    }
    for (const tinyobj::shape_t& shape : shapes_) {
      std::size_t first = 0;
      for (std::size_t f = 0; f < shape.mesh.num_face_vertices.size(); ++f) {
        std::size_t n = shape.mesh.num_face_vertices[f];
        int material = f < shape.mesh.material_ids.size() ? shape.mesh.material_ids[f] : -1;
        if (!add_polygon(&shape.mesh.indices[first], n, material_for(material))) return false;
        first += n;
      }
    }
    if (model_.materials.empty()) add_default_material(model_);
    return true;
  }

  // tinyobjloader turns OBJ's 1-based and negative (relative) indices into 0-based ones.
  bool check(int index, std::size_t count, const char* what, const char* plural) {
    if (index >= 0 && std::size_t(index) < count) return true;
    std::string w = what;
    error_ = index < 0 ? "a face uses a relative " + w + " index before the first " + w
                       : "a face uses " + w + " " + std::to_string(index + 1) + " but the file has " +
                             std::to_string(count) + " " + plural;
    return false;
  }

  bool add_polygon(const tinyobj::index_t* corners, std::size_t n, std::uint32_t material) {
    std::size_t nv = attrib_.vertices.size() / 3;
    std::size_t nn = attrib_.normals.size() / 3, nt = attrib_.texcoords.size() / 2;
    for (std::size_t k = 0; k < n; ++k) {
      const tinyobj::index_t& c = corners[k];
      if (!check(c.vertex_index, nv, "vertex", "vertices")) return false;
      if (c.normal_index != -1 && !check(c.normal_index, nn, "normal", "normals")) return false;
      if (c.texcoord_index != -1 && !check(c.texcoord_index, nt, "texture coordinate",
                                           "texture coordinates")) {
        return false;
      }
    }
    for (std::size_t k = 1; k + 1 < n; ++k) add_triangle(corners, {0, k, k + 1}, material);
    return true;
  }

  void add_triangle(const tinyobj::index_t* corners, std::array<std::size_t, 3> pick,
                    std::uint32_t material) {
    Tri tri;
    CornerNormals normals;
    CornerUvs uvs;
    bool has_normals = true, has_uvs = false;
    for (int c = 0; c < 3; ++c) {
      const tinyobj::index_t& i = corners[pick[c]];
      tri[c] = static_cast<std::uint32_t>(i.vertex_index);
      if (i.normal_index >= 0) {
        const double* n = &attrib_.normals[3 * std::size_t(i.normal_index)];
        normals[c] = {n[0], n[1], n[2]};
      } else {
        has_normals = false;  // a partly given triangle gets the face normal throughout
      }
      if (i.texcoord_index >= 0) {
        const double* t = &attrib_.texcoords[2 * std::size_t(i.texcoord_index)];
        uvs[c] = flip_v({t[0], t[1]});
        has_uvs = true;
      } else {
        uvs[c] = {0, 0};
      }
    }
    builder_.add_triangle(tri, material, has_normals ? &normals : nullptr,
                          has_uvs ? &uvs : nullptr);
  }

  const Source& source_;
  Model model_;
  tinyobj::attrib_t attrib_;
  std::vector<tinyobj::shape_t> shapes_;
  std::vector<tinyobj::material_t> materials_;
  std::vector<std::string> material_dirs_;
  std::map<std::string, int> image_by_path_;
  int default_material_ = -1;
  MeshBuilder builder_;
  std::string error_;
};

}  // namespace

Result<Model> read_obj(const Source& source) { return ObjReader(source).read(); }

}  // namespace shardkit::io::detail
