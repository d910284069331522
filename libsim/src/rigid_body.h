// Pieces as rigid bodies: the state a part rides with, and the contact response that
// lets it land on a face, tip over and spin instead of sinking into a plane.
#pragma once

#include <array>
#include <vector>

#include "shardkit/rotation.h"
#include "shardkit/track.h"
#include "shardkit/vec.h"

namespace shardkit::sim::detail {

// Mat3 (row-major), multiply(Mat3, Vec3), rotation_matrix and rotate_by_matrix are
// shardkit/rotation.h's; these are the rest a rigid body needs.
using shardkit::multiply;
Mat3 transpose(const Mat3& m);
Mat3 multiply(const Mat3& a, const Mat3& b);
Mat3 inverse(const Mat3& m);  // zero matrix for a singular one
// q advanced by angular velocity w (world frame, radians per second) over dt: the
// exact rotation by |w| dt about w, applied on the left.
Quat integrate(const Quat& q, Vec3 w, double dt);

// What a piece brings from the parts file, in its rest frame (world axes, origin at
// the centre of mass).
struct RigidShape {
  double mass = 1;
  Mat3 inertia{};                 // about the centre of mass
  std::vector<Vec3> hull;         // convex hull vertices
  double radius = 0;              // of the bounding sphere about the centre of mass
  double volume = 0;              // of the solid (the part's; a sphere's for an open surface)
  // Surface triangles (rest frame) with cumulative areas, to emit smoke from.
  std::vector<std::array<Vec3, 3>> surface;
  std::vector<double> cumulative_area;
};

struct RigidState {
  Vec3 position;         // centre of mass, world
  Quat orientation;
  Vec3 velocity;         // world units per second
  Vec3 angular_velocity; // world frame, radians per second
};

// The inverse inertia tensor in world axes for the current orientation.
Mat3 world_inverse_inertia(const RigidShape& shape, const Quat& orientation);

// Bounce of a piece off the plane through `point` with unit `normal` (the solid side
// is where the normal points): hull vertices that are below the plane, or would be
// after dt, get impulses with restitution `resilience` and Coulomb friction
// `friction`; tangential slip slower than fric_min_vel stops outright (the API's
// cutoff). Approaches slower than resting_speed do not bounce (the caller passes
// about twice what gravity adds in one step), so a piece comes to rest instead of
// chattering. The piece is then lifted so that after Move (position += v dt,
// orientation advanced by w dt) no hull vertex is below the plane.
// Returns true when it touched.
bool bounce_on_plane(const RigidShape& shape, RigidState& s, Vec3 point, Vec3 normal, double friction,
                     double resilience, double fric_min_vel, double resting_speed, double dt);

// Signed distance of the hull's lowest vertex above the plane (negative: below).
double lowest_hull_distance(const RigidShape& shape, const RigidState& s, Vec3 point, Vec3 normal);

}  // namespace shardkit::sim::detail
