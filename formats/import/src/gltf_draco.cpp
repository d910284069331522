#include "gltf_draco.h"

#include "draco_decode.h"

namespace shardkit::io::detail {
namespace {

// The bytes of buffer view `index`, checked against the loaded buffer.
bool view_bytes(const tinygltf::Model& gltf, const tinygltf::Value& index,
                const std::uint8_t*& data, std::size_t& size, std::string& error) {
  int v = index.IsInt() ? index.GetNumberAsInt() : -1;
  if (v < 0 || std::size_t(v) >= gltf.bufferViews.size()) {
    error = "KHR_draco_mesh_compression: bad bufferView";
    return false;
  }
  const tinygltf::BufferView& view = gltf.bufferViews[v];
  if (view.buffer < 0 || std::size_t(view.buffer) >= gltf.buffers.size() ||
      view.byteOffset > gltf.buffers[view.buffer].data.size() ||
      view.byteLength > gltf.buffers[view.buffer].data.size() - view.byteOffset) {
    error = "KHR_draco_mesh_compression: bufferView " + std::to_string(v) + " lies outside its buffer";
    return false;
  }
  data = gltf.buffers[view.buffer].data.data() + view.byteOffset;
  size = view.byteLength;
  return true;
}

// Values of the glTF attribute `name` (empty when the primitive has none).
bool attribute_values(const draco::Mesh& mesh, const tinygltf::Value& attributes,
                      const std::string& name, int components, std::vector<double>& out,
                      std::string& error) {
  out.clear();
  if (!attributes.Has(name)) return true;
  const tinygltf::Value& id = attributes.Get(name);
  const draco::PointAttribute* attribute =
      id.IsInt() && id.GetNumberAsInt() >= 0 ? mesh.GetAttributeByUniqueId(id.GetNumberAsInt())
                                             : nullptr;
  if (!attribute || !draco_point_values(mesh, *attribute, components, out)) {
    error = "KHR_draco_mesh_compression: attribute " + name + " is missing or damaged";
    return false;
  }
  return true;
}

}  // namespace

bool decode_draco_primitive(const tinygltf::Model& gltf, const tinygltf::Value& extension,
                            int uv_set, DracoPrimitive& out, std::string& error) {
  const std::uint8_t* data = nullptr;
  std::size_t size = 0;
  if (!view_bytes(gltf, extension.Get("bufferView"), data, size, error)) return false;
  std::unique_ptr<draco::Mesh> mesh = decode_draco_mesh(data, size, error);
  if (!mesh) {
    error = "KHR_draco_mesh_compression: " + error;
    return false;
  }
  const tinygltf::Value& attributes = extension.Get("attributes");
  if (!attributes.Has("POSITION")) {
    error = "KHR_draco_mesh_compression: no POSITION attribute";
    return false;
  }
  if (!attribute_values(*mesh, attributes, "POSITION", 3, out.positions, error) ||
      !attribute_values(*mesh, attributes, "NORMAL", 3, out.normals, error) ||
      !attribute_values(*mesh, attributes, "TEXCOORD_" + std::to_string(uv_set), 2, out.uvs, error)) {
    return false;
  }
  if (!draco_faces(*mesh, out.triangles)) {
    error = "KHR_draco_mesh_compression: a face refers past the last point";
    return false;
  }
  return true;
}

}  // namespace shardkit::io::detail
