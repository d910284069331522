// The lights of a frame as the lighting pass takes them: the scene's
// KHR_lights_punctual lights, or without any a default rig that follows the camera.
#pragma once

#include <vector>

#include "shaders.h"
#include "shardkit/render/camera.h"
#include "shardkit/render_input.h"

namespace shardkit::render {

struct LightSet {
  int count = 0;
  int kind[kMaxLights] = {};  // 0 directional, 1 point, 2 spot
  float position[kMaxLights * 3] = {}, direction[kMaxLights * 3] = {}, radiance[kMaxLights * 3] = {};
  float range[kMaxLights] = {}, cone[kMaxLights * 2] = {};
  int shadow = -1;  // index of the light with the shadow map
  Vec3 ambient;
  // Lights beyond kMaxLights are dropped; the first directional one casts the shadow.
  void add(SceneLight::Kind k, Vec3 pos, Vec3 dir, Vec3 rad, double rng, double inner, double outer);
};

struct CameraBasis {
  Vec3 forward, right, up;
};
CameraBasis basis(const Camera& camera);

// A key light from above and in front, to the camera's left (shadowed), a weaker
// fill from the right, and a little ambient.
LightSet default_lights(const Camera& camera);
LightSet scene_lights(const std::vector<SceneLight>& lights);

}  // namespace shardkit::render
