#include "shardkit/render/camera.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace shardkit::render {
namespace {

// A part's local bounding sphere: centre of its local box, radius to the farthest vertex.
Sphere local_sphere(const Mesh& mesh) {
  if (mesh.positions.empty()) return {};
  Vec3 lo = mesh.positions[0], hi = lo;
  for (const Vec3& p : mesh.positions) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  }
  Sphere s{(lo + hi) * 0.5, 0};
  for (const Vec3& p : mesh.positions) s.radius = std::max(s.radius, length(p - s.centre));
  return s;
}

// Grows an axis-aligned box by spheres, then wraps them all in one sphere around the
// box centre: not minimal, but deterministic and order independent.
struct SphereSet {
  std::vector<Sphere> spheres;
  void add(Sphere s) {
    if (is_finite(s.centre) && std::isfinite(s.radius)) spheres.push_back(s);
  }
  Sphere bound() const {
    if (spheres.empty()) return {{0, 0, 0}, 1};
    Vec3 lo = spheres[0].centre, hi = lo;
    for (const Sphere& s : spheres) {
      const Vec3 r{s.radius, s.radius, s.radius};
      const Vec3 a = s.centre - r, b = s.centre + r;
      lo = {std::min(lo.x, a.x), std::min(lo.y, a.y), std::min(lo.z, a.z)};
      hi = {std::max(hi.x, b.x), std::max(hi.y, b.y), std::max(hi.z, b.z)};
    }
    Sphere out{(lo + hi) * 0.5, 0};
    for (const Sphere& s : spheres) out.radius = std::max(out.radius, length(s.centre - out.centre) + s.radius);
    if (out.radius <= 0) out.radius = 1e-3;
    return out;
  }
};

const PieceTrack* find_piece(const Track& track, const std::string& name) {
  for (const PieceTrack& piece : track.pieces)
    if (piece.node == name) return &piece;
  return nullptr;
}

void add_part_spheres(const Part& part, const Track& track, SphereSet& set) {
  const Sphere local = local_sphere(part.mesh);
  const PieceTrack* piece = find_piece(track, part.name);
  if (piece == nullptr || piece->translation.empty()) {
    set.add({part.centre_of_mass + local.centre, local.radius});
    return;
  }
  for (std::size_t f = 0; f < piece->translation.size(); ++f) {
    const Quat q = f < piece->rotation.size() ? piece->rotation[f] : Quat{};
    set.add({piece->translation[f] + rotate_by_sandwich(q, local.centre), local.radius});
  }
}

void add_particle_spheres(const Track& track, SphereSet& set) {
  for (const ParticleTrack& group : track.groups)
    for (const ParticleSnapshot& snap : group.frames)
      for (std::size_t i = 0; i < snap.position.size(); ++i)
        set.add({snap.position[i], i < snap.size.size() ? snap.size[i] * 0.5 : 0.0});
}

}  // namespace

Sphere animation_bounds(const RenderInput& input) {
  SphereSet set;
  for (const Part& part : input.scene.parts) add_part_spheres(part, input.track, set);
  if (set.spheres.empty()) add_particle_spheres(input.track, set);
  if (set.spheres.empty())
    for (const Scenery& scenery : input.scene.scenery) set.add(local_sphere(scenery.mesh));
  return set.bound();
}

void fit_depth_to_scenery(const RenderInput& input, Camera& camera) {
  const Vec3 forward = normalized(camera.target - camera.eye);
  bool any = false;
  double nearest = 0, farthest = 0;
  for (const Scenery& scenery : input.scene.scenery)
    for (const Vec3& p : scenery.mesh.positions) {
      const double depth = dot(p - camera.eye, forward);
      if (!std::isfinite(depth)) continue;
      nearest = any ? std::min(nearest, depth) : depth;
      farthest = any ? std::max(farthest, depth) : depth;
      any = true;
    }
  if (!any || !(farthest > 0)) return;  // all of it behind the camera
  // The floor a nearer scenery vertex cannot push the near plane below: reversed
  // float depth keeps Z exact over that range.
  const double floor = length(camera.target - camera.eye) * 1e-3;
  if (nearest * 0.99 < camera.znear) camera.znear = std::max(std::min(camera.znear, floor), nearest * 0.99);
  if (camera.zfar > 0 && farthest * 1.01 > camera.zfar) camera.zfar = farthest * 1.01;
}

Camera auto_camera(const RenderInput& input, double aspect, double yfov) {
  const Sphere bounds = animation_bounds(input);
  const double half_y = yfov * 0.5;
  const double half_x = std::atan(std::tan(half_y) * std::max(aspect, 1e-6));
  const double half = std::min(half_y, half_x);
  // 5% margin so the silhouette never touches the border.
  const double distance = bounds.radius * 1.05 / std::sin(half);
  Camera camera;
  camera.target = bounds.centre;
  camera.eye = bounds.centre + normalized(kAutoDirection) * distance;
  camera.yfov = yfov;
  camera.znear = std::max(distance - bounds.radius * 1.5, distance * 1e-3);
  camera.zfar = distance + bounds.radius * 1.5;
  fit_depth_to_scenery(input, camera);
  return camera;
}

Camera scene_camera(const SceneCamera& scene) {
  Camera camera;
  camera.eye = scene.position;
  camera.target = scene.position + rotate_by_sandwich(scene.rotation, {0, 0, -1});
  camera.up = rotate_by_sandwich(scene.rotation, {0, 1, 0});
  camera.yfov = scene.yfov;
  camera.znear = scene.znear;
  camera.zfar = scene.zfar;
  return camera;
}

Vec3 safe_up(Vec3 forward, Vec3 up) {
  Vec3 f = normalized(forward);
  if (length(cross(f, normalized(up))) > 1e-6) return normalized(up);
  return std::abs(f.y) < 0.9 ? Vec3{0, 1, 0} : Vec3{0, 0, -1};
}

Mat4 look_at(Vec3 eye, Vec3 target, Vec3 up) {
  const Vec3 f = normalized(target - eye);
  const Vec3 s = normalized(cross(f, safe_up(f, up)));
  const Vec3 u = cross(s, f);
  return {s.x, u.x, -f.x, 0, s.y, u.y, -f.y, 0, s.z, u.z, -f.z, 0,
          -dot(s, eye), -dot(u, eye), dot(f, eye), 1};
}

Mat4 view_matrix(const Camera& camera) { return look_at(camera.eye, camera.target, camera.up); }

Mat4 projection_matrix(const Camera& camera, double aspect) {
  const double f = 1.0 / std::tan(camera.yfov * 0.5);
  const double n = camera.znear;
  Mat4 m{};
  m[0] = f / aspect;
  m[5] = f;
  m[11] = -1;
  if (camera.zfar <= 0 || !std::isfinite(camera.zfar)) {  // infinite far plane (glTF zfar absent)
    m[10] = -1;
    m[14] = -2 * n;
  } else {
    const double fa = camera.zfar;
    m[10] = (fa + n) / (n - fa);
    m[14] = 2 * fa * n / (n - fa);
  }
  return m;
}

std::array<double, 2> depth_to_view(const Camera& camera) {
  const double n = camera.znear;
  if (camera.zfar <= 0 || !std::isfinite(camera.zfar)) return {0, n};
  const double f = camera.zfar;
  return {-n / (f - n), n * f / (f - n)};
}

Mat4 reversed_depth_projection(const Camera& camera, double aspect) {
  Mat4 m = projection_matrix(camera, aspect);
  const std::array<double, 2> d = depth_to_view(camera);
  // clip z = -x * z_eye + y, clip w = -z_eye: z / w = x + y / view_depth.
  m[10] = -d[0];
  m[14] = d[1];
  return m;
}

Mat4 orthographic(double l, double r, double b, double t, double n, double f) {
  Mat4 m{};
  m[0] = 2 / (r - l);
  m[5] = 2 / (t - b);
  m[10] = -2 / (f - n);
  m[12] = -(r + l) / (r - l);
  m[13] = -(t + b) / (t - b);
  m[14] = -(f + n) / (f - n);
  m[15] = 1;
  return m;
}

std::array<double, 16> row_major(const Mat4& m) {
  std::array<double, 16> out{};
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) out[r * 4 + c] = m[c * 4 + r];
  return out;
}

}  // namespace shardkit::render
