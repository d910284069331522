#include "action_params.h"

#include <optional>

#include "arg_reader.h"

namespace shardkit::sim::detail {
namespace {

// ArgReader plus compiled domains: the first domain that fails to compile is kept
// and reported after any disagreement with the catalogue.
class ParamFiller {
 public:
  ParamFiller(const ActionCall& call, const PiecesBackend* backend) : args_(call), backend_(backend) {}

  double number(std::string_view name) { return args_.number(name); }
  Vec3 vector(std::string_view name) { return args_.vector(name); }
  bool flag(std::string_view name) { return args_.flag(name); }
  Domain domain(std::string_view name) {
    Result<Domain> d = Domain::compile(args_.domain(name), backend_);
    if (d) return std::move(d.value());
    if (!domain_error_) domain_error_ = d.error();
    return {};
  }

  [[nodiscard]] Status finish() const {
    if (Status s = args_.finish(); !s) return s;
    if (domain_error_) return *domain_error_;
    return {};
  }

 private:
  ArgReader args_;
  const PiecesBackend* backend_;
  std::optional<Error> domain_error_;
};

FalloffParams falloff(ParamFiller& r) {
  return {.magnitude = r.number("magnitude"), .epsilon = r.number("epsilon"), .max_radius = r.number("max_radius")};
}

// One case per kind; designated initialisers keep the field = name pairs side by side.
ActionParams fill(ActionKind kind, ParamFiller& r) {
  using K = ActionKind;
  switch (kind) {
    case K::Gravity: return GravityParams{.direction = r.vector("direction")};
    case K::Damping:
    case K::RotDamping:
      return DampingParams{.damping = r.vector("damping"),
                           .min_velocity = r.number("min_velocity"),
                           .max_velocity = r.number("max_velocity")};
    case K::Move:
      return MoveParams{.move_velocity = r.flag("move_velocity"),
                        .move_rotational_velocity = r.flag("move_rotational_velocity")};
    case K::Bounce:
      return BounceParams{.friction = r.number("friction"),
                          .resilience = r.number("resilience"),
                          .fric_min_vel = r.number("fric_min_vel"),
                          .domain = r.domain("domain")};
    case K::Avoid:
      return AvoidParams{.magnitude = r.number("magnitude"),
                         .epsilon = r.number("epsilon"),
                         .look_ahead = r.number("look_ahead"),
                         .domain = r.domain("domain")};
    case K::Explosion:
      return ExplosionParams{.center = r.vector("center"),
                             .radius = r.number("radius"),
                             .magnitude = r.number("magnitude"),
                             .sigma = r.number("sigma"),
                             .epsilon = r.number("epsilon"),
                             .velocity = r.number("velocity")};
    case K::OrbitPoint: {
      OrbitPointParams p{.center = r.vector("center")};
      FalloffParams f = falloff(r);
      p.magnitude = f.magnitude, p.epsilon = f.epsilon, p.max_radius = f.max_radius;
      return p;
    }
    case K::OrbitLine: {
      OrbitLineParams p{.point = r.vector("point"), .axis = r.vector("axis")};
      FalloffParams f = falloff(r);
      p.magnitude = f.magnitude, p.epsilon = f.epsilon, p.max_radius = f.max_radius;
      return p;
    }
    case K::Vortex:
      return VortexParams{.tip = r.vector("tip"),
                          .axis = r.vector("axis"),
                          .tightness = r.number("tightness"),
                          .max_radius = r.number("max_radius"),
                          .in_speed = r.number("in_speed"),
                          .up_speed = r.number("up_speed"),
                          .around_speed = r.number("around_speed")};
    case K::Jet: return JetParams{.domain = r.domain("domain"), .acceleration = r.domain("acceleration")};
    case K::RandomAccel:
    case K::RandomDisplace:
    case K::RandomVelocity:
    case K::RandomRotVelocity: return RandomParams{.domain = r.domain("domain")};
    case K::SpeedClamp: return SpeedClampParams{.min_speed = r.number("min_speed"), .max_speed = r.number("max_speed")};
    case K::TargetColor:
      return TargetColorParams{.color = r.vector("color"), .alpha = r.number("alpha"), .scale = r.number("scale")};
    case K::TargetSize: return TargetSizeParams{.size = r.vector("size"), .scale = r.number("scale")};
    case K::TargetVelocity:
    case K::TargetRotVelocity:
      return TargetVelocityParams{.velocity = r.vector("velocity"), .scale = r.number("scale")};
    case K::Gravitate:
    case K::MatchVelocity:
    case K::MatchRotVelocity:
    case K::Follow: return falloff(r);
    case K::KillOld:
      return KillOldParams{.age_limit = r.number("age_limit"), .kill_less_than = r.flag("kill_less_than")};
    case K::Sink:
    case K::SinkVelocity: return SinkParams{.kill_inside = r.flag("kill_inside"), .domain = r.domain("domain")};
    case K::Source: return SourceParams{.rate = r.number("rate"), .domain = r.domain("domain")};
    case K::Vertex: return VertexParams{.position = r.vector("position")};
    case K::CopyVertexB:
      return CopyVertexBParams{.copy_position = r.flag("copy_position"), .copy_velocity = r.flag("copy_velocity")};
    case K::Restore:
      return RestoreParams{.time_left = r.number("time_left"),
                           .restore_velocity = r.flag("restore_velocity"),
                           .restore_rotational_velocity = r.flag("restore_rotational_velocity")};
    case K::Sort:
      return SortParams{.eye = r.vector("eye"), .look = r.vector("look"), .front_to_back = r.flag("front_to_back")};
  }
  return GravityParams{};  // not reached: every kind has its case (-Wswitch)
}

}  // namespace

Result<ActionParams> read_action_params(const ActionCall& call, const PiecesBackend* backend) {
  ParamFiller r(call, backend);
  ActionParams params = fill(call.kind, r);
  if (Status s = r.finish(); !s) return s.error();
  return params;
}

}  // namespace shardkit::sim::detail
