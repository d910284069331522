// Cameras and the matrices render needs, in double precision: look-at, perspective,
// and auto-framing of a whole animation (one camera for every frame).
#pragma once

#include "shardkit/render_input.h"
#include "shardkit/rotation.h"  // multiply, rotate_by_sandwich, rigid_transform
#include "shardkit/vec.h"

namespace shardkit::render {

struct Camera {
  Vec3 eye{0, 0, 5}, target{0, 0, 0}, up{0, 1, 0};
  double yfov = 0.8;                 // radians, vertical
  double znear = 0.01, zfar = 1000;  // zfar 0 = infinite
};

struct Sphere {
  Vec3 centre;
  double radius = 0;
};

// The camera looks from kAutoDirection (normalised) toward the centre.
inline constexpr Vec3 kAutoDirection{1, 0.8, 1.4};

// Bounds of every part over every frame (the rest pose when the track has no
// frames); the particles' bounds when there are no parts; the scenery's when there
// are neither; a unit sphere for nothing. Scenery never widens the parts' bounds:
// a floor quad many times the scene's size would shrink the parts in the picture.
Sphere animation_bounds(const RenderInput& input);
// Moves znear and zfar out so that the scenery in front of the camera is inside the
// frustum: zfar to its farthest vertex, znear toward its nearest one but never below
// 1e-3 of the eye's distance to the target. Nothing changes without scenery.
void fit_depth_to_scenery(const RenderInput& input, Camera& camera);
// Fits animation_bounds in both the vertical (yfov) and horizontal field of view,
// then fit_depth_to_scenery.
Camera auto_camera(const RenderInput& input, double aspect, double yfov);
// A glTF camera node: looks down its local -z with local +y up.
Camera scene_camera(const SceneCamera& camera);

// Column-major (glTF's layout, shardkit::Mat4). The camera looks down -z (OpenGL).
Mat4 view_matrix(const Camera& camera);
Mat4 projection_matrix(const Camera& camera, double aspect);
// The same frustum with depth reversed for glClipControl(GL_LOWER_LEFT,
// GL_ZERO_TO_ONE): depth d = x + y / view_depth, 1 at znear and 0 at zfar (or at
// infinity). depth_to_view gives {x, y}, so that view_depth = y / (d - x).
Mat4 reversed_depth_projection(const Camera& camera, double aspect);
std::array<double, 2> depth_to_view(const Camera& camera);
Mat4 orthographic(double left, double right, double bottom, double top, double znear, double zfar);
Mat4 look_at(Vec3 eye, Vec3 target, Vec3 up);
std::array<double, 16> row_major(const Mat4& m);

// Any vector not parallel to `forward`, preferring `up`.
Vec3 safe_up(Vec3 forward, Vec3 up);

}  // namespace shardkit::render
