#include "draco_decode.h"

#include <draco/compression/decode.h>

namespace shardkit::io::detail {

std::unique_ptr<draco::Mesh> decode_draco_mesh(const std::uint8_t* data, std::size_t size,
                                               std::string& error) {
  draco::DecoderBuffer buffer;
  buffer.Init(reinterpret_cast<const char*>(data), size);
  auto type = draco::Decoder::GetEncodedGeometryType(&buffer);
  if (!type.ok()) {
    error = "not Draco data: " + type.status().error_msg_string();
    return nullptr;
  }
  if (type.value() != draco::TRIANGULAR_MESH) {
    error = "no faces: the Draco data holds a point cloud";
    return nullptr;
  }
  draco::Decoder decoder;
  auto mesh = decoder.DecodeMeshFromBuffer(&buffer);
  if (!mesh.ok()) {
    error = "cannot decode Draco mesh: " + mesh.status().error_msg_string();
    return nullptr;
  }
  return std::move(mesh).value();
}

bool draco_point_values(const draco::Mesh& mesh, const draco::PointAttribute& attribute,
                        int components, std::vector<double>& out) {
  out.assign(std::size_t(mesh.num_points()) * components, 0.0);
  for (draco::PointIndex p(0); p < mesh.num_points(); ++p) {
    draco::AttributeValueIndex value = attribute.mapped_index(p);
    if (value.value() >= attribute.size()) return false;
    double v[4] = {0, 0, 0, 0};
    if (!attribute.ConvertValue<double>(value, static_cast<std::int8_t>(components), v)) return false;
    for (int c = 0; c < components; ++c) out[std::size_t(p.value()) * components + c] = v[c];
  }
  return true;
}

bool draco_faces(const draco::Mesh& mesh, std::vector<std::array<std::uint32_t, 3>>& out) {
  out.clear();
  out.reserve(mesh.num_faces());
  for (draco::FaceIndex f(0); f < mesh.num_faces(); ++f) {
    const draco::Mesh::Face& face = mesh.face(f);
    std::array<std::uint32_t, 3> tri;
    for (int c = 0; c < 3; ++c) {
      if (face[c].value() >= mesh.num_points()) return false;
      tri[c] = face[c].value();
    }
    out.push_back(tri);
  }
  return true;
}

}  // namespace shardkit::io::detail
