// Draco .drc bitstreams: a triangle mesh with POSITION and optional NORMAL and
// TEX_COORD attributes. Draco files are made from OBJ/PLY sources, so their UVs use
// the v-up convention and are flipped into glTF's like those readers do.
#include "draco_decode.h"
#include "mesh_builder.h"
#include "readers.h"

namespace shardkit::io::detail {
namespace {

// Per-point values of a named attribute (empty when the mesh has none).
bool named_values(const draco::Mesh& mesh, draco::GeometryAttribute::Type type, int components,
                  std::vector<double>& out) {
  out.clear();
  const draco::PointAttribute* attribute = mesh.GetNamedAttribute(type);
  return !attribute || draco_point_values(mesh, *attribute, components, out);
}

}  // namespace

Result<Model> read_drc(const Source& source) {
  std::string error;
  std::unique_ptr<draco::Mesh> mesh =
      decode_draco_mesh(source.bytes.data(), source.bytes.size(), error);
  if (!mesh) return file_error(source, error);
  if (!mesh->GetNamedAttribute(draco::GeometryAttribute::POSITION)) {
    return file_error(source, "Draco mesh has no POSITION attribute");
  }
  std::vector<double> p, n, t;
  std::vector<Tri> faces;
  if (!named_values(*mesh, draco::GeometryAttribute::POSITION, 3, p) ||
      !named_values(*mesh, draco::GeometryAttribute::NORMAL, 3, n) ||
      !named_values(*mesh, draco::GeometryAttribute::TEX_COORD, 2, t) || !draco_faces(*mesh, faces)) {
    return file_error(source, "damaged Draco attribute or face data");
  }
  MeshBuilder builder;
  builder.reserve(p.size() / 3, faces.size());
  for (std::size_t i = 0; i < p.size(); i += 3) builder.add_position({p[i], p[i + 1], p[i + 2]});
  for (const Tri& tri : faces) {
    CornerNormals cn;
    CornerUvs cu;
    for (int c = 0; c < 3; ++c) {
      std::size_t v = tri[c];
      if (!n.empty()) cn[c] = {n[3 * v], n[3 * v + 1], n[3 * v + 2]};
      if (!t.empty()) cu[c] = flip_v({t[2 * v], t[2 * v + 1]});
    }
    builder.add_triangle(tri, 0, n.empty() ? nullptr : &cn, t.empty() ? nullptr : &cu);
  }
  Model model;
  model.mesh = builder.finish();
  add_default_material(model);
  return model;
}

}  // namespace shardkit::io::detail
