// What render draws, as data: the parts and their animation (from simulate's
// output, or a static fracture output), the particle groups, and the cameras and
// lights the glTF file carries.
#pragma once

#include <string>
#include <vector>

#include "shardkit/model.h"
#include "shardkit/track.h"

namespace shardkit {

struct SceneCamera {
  std::string name;        // the camera node's name
  Vec3 position;           // world
  Quat rotation;           // world; looks down its local -z, up is local +y (glTF)
  double yfov = 0.8;       // radians
  double znear = 0.01, zfar = 1000;  // zfar 0 = infinite
  // Per frame of the track when the node is animated (a script's moving camera; the
  // node is a scene root), else empty; position and rotation are then frame 0's.
  std::vector<Vec3> track_position;
  std::vector<Quat> track_rotation;
};

struct SceneLight {  // KHR_lights_punctual
  enum class Kind { Directional, Point, Spot } kind = Kind::Directional;
  std::string name;
  Vec3 position;           // world
  Vec3 direction{0, 0, -1};  // world (the node's local -z)
  Vec3 color{1, 1, 1};
  double intensity = 1;
  double range = 0;        // 0 = infinite
  double inner_cone = 0, outer_cone = 0.7853981633974483;
};

struct RenderInput {
  PartsScene scene;        // parts with their rest transforms (translation = centre of mass)
  Track track;             // frames = 0 for a static file: draw the rest pose as frame 0
  std::vector<SceneCamera> cameras;
  std::vector<SceneLight> lights;
};

}  // namespace shardkit
