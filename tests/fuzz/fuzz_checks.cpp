#include "fuzz_checks.h"

#include <cmath>
#include <string>

#include "fuzz_target.h"
#include "shardkit/value_range.h"

namespace shardkit::fuzz {
namespace {

void check_mesh(const Mesh& mesh, std::size_t material_count, const ValueRange& positions) {
  for (const Vec3& p : mesh.positions) require(in_range(p, positions), "a position out of range was accepted");
  for (const auto& t : mesh.triangles) {
    for (std::uint32_t v : t) require(v < mesh.positions.size(), "a triangle index beyond the positions");
  }
  require(mesh.triangle_material.size() == mesh.triangles.size(), "one material per triangle");
  for (std::uint32_t m : mesh.triangle_material) require(m < material_count, "a material index beyond the materials");
  const std::size_t corners = 3 * mesh.triangles.size();
  require(mesh.corner_normals.empty() || mesh.corner_normals.size() == corners, "normals per corner");
  require(mesh.corner_uvs.empty() || mesh.corner_uvs.size() == corners, "UVs per corner");
  for (const Vec3& n : mesh.corner_normals) require(is_finite(n), "a non-finite normal");
  for (const Vec2& uv : mesh.corner_uvs) require(in_range(uv, kFloatRange), "a UV out of the float range");
}

void check_materials(const std::vector<Material>& materials, std::size_t image_count) {
  for (const Material& m : materials) {
    require(m.base_color_image < static_cast<int>(image_count), "a texture index beyond the images");
    require(material_problem(m) == nullptr, "a material with a non-finite factor");
  }
}

}  // namespace

void check_model(const Model& model) {
  require(!model.materials.empty(), "a model without a material");
  check_materials(model.materials, model.images.size());
  check_mesh(model.mesh, model.materials.size(), kCoordinateRange);
}

void check_parts_scene(const PartsScene& scene) {
  check_materials(scene.materials, scene.images.size());
  require(scene.interior_material < static_cast<int>(scene.materials.size()), "interior material out of range");
  for (const Part& part : scene.parts) {
    require(in_range(part.centre_of_mass, kCoordinateRange), "a centre of mass out of range");
    check_mesh(part.mesh, scene.materials.size(), kCoordinateRange);
    require(std::isfinite(part.volume) && std::isfinite(part.mass), "a non-finite volume or mass");
  }
}

void check_render_input(const RenderInput& input) {
  check_parts_scene(input.scene);
  const Track& track = input.track;
  require(std::isfinite(track.fps) && track.fps > 0, "fps not finite and positive");
  require(track.frames >= 0, "a negative frame count");
  for (const PieceTrack& piece : track.pieces) {
    require(piece.translation.size() == piece.rotation.size(), "translations and rotations differ in count");
    for (const Vec3& t : piece.translation) require(in_range(t, kCoordinateRange), "a translation out of range");
  }
  for (const SceneCamera& camera : input.cameras) {
    require(in_range(camera.position, kCoordinateRange), "a camera position out of range");
    require(std::isfinite(camera.yfov), "a non-finite field of view");
  }
}

void check_frame_image(const FrameImage& image) {
  require(image.width > 0 && image.height > 0, "an empty image was accepted");
  const std::size_t pixels = static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height);
  require(image.rgba.empty() || image.rgba.size() == 4 * pixels, "rgba size");
  require(image.depth.empty() || image.depth.size() == pixels, "depth size");
  require(image.normal.empty() || image.normal.size() == 3 * pixels, "normal size");
  require(image.id.empty() || image.id.size() == pixels, "id size");
}

}  // namespace shardkit::fuzz
