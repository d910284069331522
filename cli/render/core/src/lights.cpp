#include "lights.h"

#include <algorithm>
#include <cmath>

namespace shardkit::render {
namespace {

void put3(float* out, Vec3 v) {
  out[0] = float(v.x);
  out[1] = float(v.y);
  out[2] = float(v.z);
}

}  // namespace

void LightSet::add(SceneLight::Kind k, Vec3 pos, Vec3 dir, Vec3 rad, double rng, double inner, double outer) {
  if (count >= kMaxLights) return;
  const int i = count++;
  kind[i] = k == SceneLight::Kind::Directional ? 0 : (k == SceneLight::Kind::Point ? 1 : 2);
  put3(position + 3 * i, pos);
  put3(direction + 3 * i, normalized(dir));
  put3(radiance + 3 * i, rad);
  range[i] = float(std::max(rng, 0.0));
  // KHR_lights_punctual's cone attenuation as a scale and an offset of cos(angle).
  const double scale = 1.0 / std::max(0.001, std::cos(inner) - std::cos(outer));
  cone[2 * i] = float(scale);
  cone[2 * i + 1] = float(-std::cos(outer) * scale);
  if (shadow < 0 && kind[i] == 0) shadow = i;
}

CameraBasis basis(const Camera& camera) {
  const Vec3 f = normalized(camera.target - camera.eye);
  const Vec3 r = normalized(cross(f, safe_up(f, camera.up)));
  return {f, r, cross(r, f)};
}

// Without scene lights: a key light from above and in front, to the camera's left
// (shadowed), a weaker fill from the right, and a little ambient. They follow the
// camera so that any view is lit from the front.
LightSet default_lights(const Camera& camera) {
  const CameraBasis b = basis(camera);
  LightSet set;
  const Vec3 key = normalized(b.right * -0.45 + b.up * 0.85 - b.forward * 0.6);
  const Vec3 fill = normalized(b.right * 0.8 + b.up * 0.1 - b.forward * 0.5);
  set.add(SceneLight::Kind::Directional, {}, -key, {2.6, 2.6, 2.6}, 0, 0, 0.78);
  set.add(SceneLight::Kind::Directional, {}, -fill, {0.7, 0.7, 0.75}, 0, 0, 0.78);
  set.shadow = 0;
  set.ambient = {0.06, 0.06, 0.065};
  return set;
}

LightSet scene_lights(const std::vector<SceneLight>& lights) {
  LightSet set;
  for (const SceneLight& l : lights)
    set.add(l.kind, l.position, l.direction, l.color * l.intensity, l.range, l.inner_cone, l.outer_cone);
  return set;
}

}  // namespace shardkit::render
