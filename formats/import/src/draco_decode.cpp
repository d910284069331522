#include "draco_decode.h"

#include <draco/compression/config/compression_shared.h>
#include <draco/compression/decode.h>
#include <draco/compression/point_cloud/point_cloud_decoder.h>
#include <draco/core/varint_decoding.h>
#include <draco/metadata/geometry_metadata.h>
#include <draco/metadata/metadata_decoder.h>

namespace shardkit::io::detail {
namespace {

// Draco sizes its tables from the face and vertex counts at the start of the
// connectivity data before it reads the data behind them, so 300 bytes could make it
// reserve gigabytes. Real meshes take about a byte a face (the Stanford bunny's 70k
// faces: 120 kB); a file may claim 64 times its size, plus 4096 for the smallest.
constexpr std::uint64_t kDracoCountsPerByte = 64;
constexpr std::uint64_t kDracoCountAllowance = 4096;

template <class T>
bool read_count(draco::DecoderBuffer& buffer, bool varint, std::uint64_t& out) {
  T value = 0;
  const bool ok = varint ? draco::DecodeVarint(&value, &buffer) : buffer.Decode(&value);
  out = value;
  return ok;
}

// The face and vertex counts of a mesh's connectivity header (both encodings, every
// bitstream version Draco 1.5 decodes), checked against the payload's size. A header
// that cannot be read is left for Draco's own decoder to reject.
bool counts_fit_bytes(const std::uint8_t* data, std::size_t size, std::string& error) {
  draco::DecoderBuffer buffer;
  buffer.Init(reinterpret_cast<const char*>(data), size);
  draco::DracoHeader header;
  if (!draco::PointCloudDecoder::DecodeHeader(&buffer, &header).ok()) return true;
  const std::uint16_t version = DRACO_BITSTREAM_VERSION(header.version_major, header.version_minor);
  buffer.set_bitstream_version(version);
  // As Draco's PointCloudDecoder::Decode: the metadata flag counts from bitstream 1.3.
  if (version >= DRACO_BITSTREAM_VERSION(1, 3) && (header.flags & METADATA_FLAG_MASK)) {
    draco::MetadataDecoder metadata;
    draco::GeometryMetadata geometry;
    if (!metadata.DecodeGeometryMetadata(&buffer, &geometry)) return true;
  }
  const bool varint = version >= DRACO_BITSTREAM_VERSION(2, 0);
  std::uint64_t faces = 0, vertices = 0, skipped = 0;
  if (header.encoder_method == draco::MESH_EDGEBREAKER_ENCODING) {
    std::uint8_t traversal = 0;
    if (!buffer.Decode(&traversal)) return true;
    if (version < DRACO_BITSTREAM_VERSION(2, 2) && !read_count<std::uint32_t>(buffer, varint, skipped)) return true;
    if (!read_count<std::uint32_t>(buffer, varint, vertices) || !read_count<std::uint32_t>(buffer, varint, faces))
      return true;
  } else if (header.encoder_method == draco::MESH_SEQUENTIAL_ENCODING) {
    const bool counts_varint = version >= DRACO_BITSTREAM_VERSION(2, 2);
    if (!read_count<std::uint32_t>(buffer, counts_varint, faces) ||
        !read_count<std::uint32_t>(buffer, counts_varint, vertices))
      return true;
  }
  const std::uint64_t limit = kDracoCountsPerByte * size + kDracoCountAllowance;
  if (faces > limit || vertices > limit) {
    error = "the Draco data claims " + std::to_string(faces) + " faces and " + std::to_string(vertices) +
            " vertices in " + std::to_string(size) + " bytes (at most " + std::to_string(kDracoCountsPerByte) +
            " a byte)";
    return false;
  }
  return true;
}

}  // namespace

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
  if (!counts_fit_bytes(data, size, error)) return nullptr;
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
