// Scenes built in code for the renderer's tests, and a renderer that fails the
// test with a clear message when EGL cannot start.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <memory>
#include <string>

#include "shapes.h"
#include "shardkit/render/renderer.h"

namespace shardkit::render::test {

// A part whose mesh is `mesh` (world space) recentred on `centre`: positions become
// relative to the centre of mass, as fracture writes them.
inline Part make_part(Mesh mesh, Vec3 centre, const std::string& name) {
  for (Vec3& p : mesh.positions) p = p - centre;
  Part part;
  part.name = name;
  part.centre_of_mass = centre;
  part.mesh = std::move(mesh);
  return part;
}

// Smooth normals for a sphere around its local origin: corner normal = position.
inline Mesh with_sphere_normals(Mesh m) {
  m.corner_normals.clear();
  for (const auto& t : m.triangles)
    for (std::uint32_t v : t) m.corner_normals.push_back(normalized(m.positions[v]));
  return m;
}

inline RenderInput scene_of(std::vector<Part> parts) {
  RenderInput input;
  input.scene.parts = std::move(parts);
  input.scene.materials.push_back(Material{.name = "surface", .base_color = {0.8, 0.8, 0.8, 1}});
  return input;
}

inline RenderInput unit_sphere_scene() {
  return scene_of({make_part(with_sphere_normals(shardkit::test::uv_sphere_mesh({}, 1, 128, 256)), {}, "part_000")});
}

inline std::unique_ptr<Renderer> make_renderer(const RenderSettings& settings) {
  Result<std::unique_ptr<Renderer>> r = Renderer::create(settings);
  if (!r) {
    ADD_FAILURE() << "the OpenGL renderer could not start (EGL, Mesa llvmpipe; `make test` installs "
                     "libegl-mesa0 libgl1-mesa-dri): "
                  << r.error().message;
    return nullptr;
  }
  return std::move(*r);
}

inline RenderSettings square(int size, int samples) {
  RenderSettings s;
  s.width = s.height = size;
  s.samples = samples;
  return s;
}

inline Camera camera_on_z(double distance, double yfov) {
  Camera c;
  c.eye = {0, 0, distance};
  c.target = {0, 0, 0};
  c.yfov = yfov;
  c.znear = 0.05;
  c.zfar = 100;
  return c;
}

inline std::size_t count_ids(const FrameImage& image, std::uint32_t id) {
  std::size_t n = 0;
  for (std::uint32_t v : image.id) n += v == id;
  return n;
}

inline std::size_t pixel(const FrameImage& image, int x, int y) { return std::size_t(y) * image.width + x; }

}  // namespace shardkit::render::test
