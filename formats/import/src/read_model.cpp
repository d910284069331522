// Entry points: read the bytes, pick the format (name, extension, then content),
// hand over to one reader, and keep every exception inside.
#include "shardkit/io/read_model.h"

#include <algorithm>
#include <filesystem>
#include <new>

#include "shardkit/guard.h"
#include "shardkit/value_range.h"
#include "readers.h"
#include "sniff.h"

namespace shardkit::io {
namespace {

const char* const kExpected = "(expected .obj, .ply, .stl, .off, .gltf, .glb or .drc)";

bool is_format(const std::string& f) {
  return f == "obj" || f == "ply" || f == "stl" || f == "off" || f == "gltf" || f == "glb" ||
         f == "drc";
}

// The display name's stem; "stdin" for standard input.
std::string model_name(const std::string& display_name) {
  if (display_name == "-" || display_name == "stdin") return "stdin";
  return std::filesystem::path(display_name).stem().string();
}

Result<Model> dispatch(const detail::Source& source, const std::string& format) {
  if (format == "obj") return detail::read_obj(source);
  if (format == "ply") return detail::read_ply(source);
  if (format == "stl") return detail::read_stl(source);
  if (format == "off") return detail::read_off(source);
  if (format == "gltf") return detail::read_gltf(source, false);
  if (format == "glb") return detail::read_gltf(source, true);
  return detail::read_drc(source);
}

// Every reader's values against the ranges fracture needs (value_range.h), once for
// all formats: a bad one is the input's fault and is named as such here, before
// libfracture (and CGAL) sees it. glTF checks more, per node and accessor.
Status check_values(const Model& model, const std::string& name) {
  const Mesh& mesh = model.mesh;
  for (const Material& m : model.materials) {
    if (const char* problem = material_problem(m)) return input_error(name + ": material '" + m.name + "' " + problem);
  }
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
    if (const char* problem = position_problem(mesh.positions[v])) {
      return input_error(name + ": vertex " + std::to_string(v) + " " + problem);
    }
  }
  auto corner = [&](std::size_t c) {
    return name + ": triangle " + std::to_string(c / 3) + " corner " + std::to_string(c % 3);
  };
  for (std::size_t c = 0; c < mesh.corner_uvs.size(); ++c) {
    if (!in_range(mesh.corner_uvs[c], kFloatRange)) return input_error(corner(c) + ": texture coordinate " + kFloatRange.says);
  }
  // Normals are written as floats too (a NaN one used to reach the writer's checks,
  // which blamed the output).
  for (std::size_t c = 0; c < mesh.corner_normals.size(); ++c) {
    if (!in_range(mesh.corner_normals[c], kFloatRange)) return input_error(corner(c) + ": normal " + kFloatRange.says);
  }
  return {};
}

Result<Model> read_checked(const std::vector<std::uint8_t>& bytes, const std::string& name,
                           const std::string& base_dir, std::string format) {
  if (format.empty()) format = format_from_extension(name);
  if (format.empty()) format = sniff_format(bytes);
  if (!is_format(format)) return input_error(name + ": unknown mesh format " + kExpected);
  detail::Source source{bytes, name, base_dir};
  Result<Model> model = dispatch(source, format);
  if (!model.ok()) return model;
  if (Status s = check_values(*model, name); !s) return s.error();
  model->name = model_name(name);
  return model;
}

}  // namespace

std::string format_from_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  if (!ext.empty()) ext.erase(0, 1);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return is_format(ext) ? ext : std::string();
}

std::string sniff_format(const std::vector<std::uint8_t>& bytes) {
  return detail::sniff(bytes);
}

Result<Model> read_model_bytes(const std::vector<std::uint8_t>& bytes,
                               const std::string& display_name, const std::string& base_dir,
                               const std::string& format) {
  return guard(display_name, "reading the mesh", [&] { return read_checked(bytes, display_name, base_dir, format); });
}

Result<Model> read_model(const std::string& path, const ReadOptions& options) {
  if (!options.format.empty() && !is_format(options.format)) {
    return input_error(path + ": unknown mesh format '" + options.format + "' " + kExpected);
  }
  return read_path_with(path, [&](const auto& bytes, const std::string& name, const std::string& dir) {
    return read_model_bytes(bytes, name, dir, options.format);
  });
}

}  // namespace shardkit::io
