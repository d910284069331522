// Compiling an ActionCall into an Op: parameters by name (action_params.h), the
// range checks (check_ranges.h, the same the parser makes, for Scripts built
// without it), checks the parser cannot make (domain kinds an action supports),
// float factors for the hot loops.
#include "actions.h"

#include <cmath>
#include <string>

#include "catalogue.h"
#include "check_ranges.h"

namespace shardkit::sim::detail {
namespace {

using K = ActionKind;
using D = DomainKind;

Error action_error(const ActionCall& call, const std::string& what) {
  return input_error(located(call.at, std::string(action_info(call.kind).name) + ": " + what));
}

bool one_of(DomainKind k, std::initializer_list<DomainKind> kinds) {
  for (DomainKind x : kinds)
    if (k == x) return true;
  return false;
}

float fl(double x) { return static_cast<float>(x); }

// ---- the hot loops' float factors, once per op ----

void prepare(GravityParams& p, double dt) {
  for (int i = 0; i < 3; ++i) p.dv[i] = fl(p.direction[i] * dt);
}

void prepare(DampingParams& p, double dt) {
  // Linear in dt, as the API: v *= 1 - (1 - d) dt, not pow(d, dt).
  for (int i = 0; i < 3; ++i) p.scale[i] = fl(1 - (1 - p.damping[i]) * dt);
  p.min2 = fl(p.min_velocity * p.min_velocity);
  p.max2 = fl(p.max_velocity * p.max_velocity);
}

void prepare(MoveParams& p, double dt) { p.dt = fl(dt); }

void prepare(BounceParams& p, double dt) {
  const Domain& plane = p.domain;
  p.plane = {fl(1 - p.friction), fl(p.resilience), fl(p.fric_min_vel * p.fric_min_vel), fl(dt),
             fl(plane.n.x),      fl(plane.n.y),    fl(plane.n.z),                      fl(plane.d)};
}

template <class P>
void prepare(P&, double) {}  // computes in double from the parameters themselves

// ---- what only the engine can check ----

Status check_supported(const Op& op) {
  const ActionCall& call = *op.call;
  switch (op.kind) {
    case K::Bounce:
      if (op.backend) break;  // the backend checks its own (PiecesBackend::check_bounce)
      if (D kind = op.get<BounceParams>().domain.kind;
          !one_of(kind, {D::Triangle, D::Rectangle, D::Disc, D::Plane, D::Sphere, D::Box}))
        return action_error(call, std::string("cannot bounce off a ") + domain_info(kind).name);
      break;
    case K::Avoid:
      if (D kind = op.get<AvoidParams>().domain.kind;
          !one_of(kind, {D::Triangle, D::Rectangle, D::Disc, D::Plane, D::Sphere}))
        return action_error(call, std::string("cannot avoid a ") + domain_info(kind).name);
      break;
    case K::Source:
    case K::Vertex:
      if (op.backend) return action_error(call, "the pieces group cannot create particles");
      break;
    default:
      break;
  }
  return {};
}

bool is_group_op(ActionKind k) {
  return k == K::Gravitate || k == K::MatchVelocity || k == K::MatchRotVelocity || k == K::Follow ||
         k == K::Source || k == K::Vertex || k == K::Sort;
}

}  // namespace

Result<Op> compile_op(const ActionCall& call, double dt, bool pieces_group, const PiecesBackend* backend) {
  Op op;
  op.kind = call.kind;
  op.call = &call;
  Result<ActionParams> params = read_action_params(call, backend);
  if (!params) return params.error();
  op.params = std::move(params.value());
  if (std::optional<RangeError> e = action_range_error(action_info(call.kind), call.args))
    return action_error(call, e->message);
  // The pieces group's Bounce, Sink and Move are the backend's; its Source and Vertex
  // are flagged too, so that check_supported() rejects them.
  op.backend = pieces_group && (call.kind == K::Bounce || call.kind == K::Sink || call.kind == K::Move ||
                                call.kind == K::Source || call.kind == K::Vertex);
  op.per_particle = !op.backend && !is_group_op(call.kind);
  op.kills = call.kind == K::KillOld || call.kind == K::Sink || call.kind == K::SinkVelocity;
  if (Status s = check_supported(op); !s) return s.error();
  if (op.backend && backend != nullptr && call.kind == K::Bounce)
    if (Status v = backend->check_bounce(op.get<BounceParams>()); !v) return action_error(call, v.error().message);
  std::visit([dt](auto& p) { prepare(p, dt); }, op.params);
  return op;
}

void set_block_timing(OpRun& r, double since) {
  if (const auto* e = std::get_if<ExplosionParams>(&r.op->params))
    r.radius = e->velocity > 0 ? e->velocity * since : e->radius;
  if (const auto* p = std::get_if<RestoreParams>(&r.op->params)) r.time_left = p->time_left - since;
}

}  // namespace shardkit::sim::detail
