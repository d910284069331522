// Each action's parameters as a struct whose fields are named after the catalogue's
// parameter names (catalogue.cpp), filled by name (arg_reader.h), so the engine
// reads p.friction, never "the first number". Domains come compiled. Fields after
// "derived" are not parameters: factors precomputed once from them and dt, in
// float, for the fused hot loops (actions_particle.cpp).
#pragma once

#include <variant>

#include "domains.h"
#include "pieces_hook.h"
#include "shardkit/result.h"
#include "shardkit/sim/script.h"

namespace shardkit::sim::detail {

struct GravityParams {
  Vec3 direction;
  float dv[3] = {};  // derived: direction * dt
};
struct DampingParams {  // Damping and RotDamping
  Vec3 damping;
  double min_velocity = 0, max_velocity = 0;
  float scale[3] = {};         // derived: 1 - (1 - damping) dt per component (linear in dt, as the API)
  float min2 = 0, max2 = 0;    // derived: the speed band, squared
};
struct MoveParams {
  bool move_velocity = true, move_rotational_velocity = true;
  float dt = 0;  // derived
};
struct PlaneBounce {  // derived: Bounce off a Plane, as the vectorised loop reads it
  float keep, res, cut2, dt, nx, ny, nz, d;  // 1 - friction, resilience, fric_min_vel^2, dt, plane
};
struct BounceParams {
  double friction = 0, resilience = 0, fric_min_vel = 0;
  Domain domain;
  PlaneBounce plane{};  // derived, for a Plane domain
};
struct AvoidParams {
  double magnitude = 0, epsilon = 0, look_ahead = 0;
  Domain domain;
};
struct ExplosionParams {
  Vec3 center;
  double radius = 0, magnitude = 0, sigma = 0, epsilon = 0, velocity = 0;
};
struct OrbitPointParams {
  Vec3 center;
  double magnitude = 0, epsilon = 0, max_radius = 0;
};
struct OrbitLineParams {
  Vec3 point, axis;
  double magnitude = 0, epsilon = 0, max_radius = 0;
};
struct VortexParams {
  Vec3 tip, axis;
  double tightness = 0, max_radius = 0, in_speed = 0, up_speed = 0, around_speed = 0;
};
struct JetParams {
  Domain domain, acceleration;
};
struct RandomParams {  // RandomAccel, RandomDisplace, RandomVelocity, RandomRotVelocity
  Domain domain;
};
struct SpeedClampParams {
  double min_speed = 0, max_speed = 0;
};
struct TargetColorParams {
  Vec3 color;
  double alpha = 0, scale = 0;
};
struct TargetSizeParams {
  Vec3 size;
  double scale = 0;
};
struct TargetVelocityParams {  // TargetVelocity and TargetRotVelocity
  Vec3 velocity;
  double scale = 0;
};
struct FalloffParams {  // Gravitate, MatchVelocity, MatchRotVelocity, Follow
  double magnitude = 0, epsilon = 0, max_radius = 0;
};
struct KillOldParams {
  double age_limit = 0;
  bool kill_less_than = false;
};
struct SinkParams {  // Sink and SinkVelocity
  bool kill_inside = false;
  Domain domain;
};
struct SourceParams {
  double rate = 0;
  Domain domain;
};
struct VertexParams {
  Vec3 position;
};
struct CopyVertexBParams {
  bool copy_position = true, copy_velocity = false;
};
struct RestoreParams {
  double time_left = 0;
  bool restore_velocity = true, restore_rotational_velocity = true;
};
struct SortParams {
  Vec3 eye, look;
  bool front_to_back = false;
};

using ActionParams =
    std::variant<GravityParams, DampingParams, MoveParams, BounceParams, AvoidParams, ExplosionParams,
                 OrbitPointParams, OrbitLineParams, VortexParams, JetParams, RandomParams, SpeedClampParams,
                 TargetColorParams, TargetSizeParams, TargetVelocityParams, FalloffParams, KillOldParams, SinkParams,
                 SourceParams, VertexParams, CopyVertexBParams, RestoreParams, SortParams>;

// The call's arguments by name into its kind's struct, domains compiled (a Pieces
// domain against backend). Internal error when the struct and the catalogue
// disagree (see ArgReader); input error for a domain that does not compile.
[[nodiscard]] Result<ActionParams> read_action_params(const ActionCall& call, const PiecesBackend* backend);

}  // namespace shardkit::sim::detail
