// Compiling an ActionCall into an Op: arguments by catalogue position, checks the
// parser cannot make (domain kinds an action supports), float factors for the hot
// loops.
#include "actions.h"

#include <cmath>
#include <string>

#include "catalogue.h"

namespace shardkit::sim::detail {
namespace {

Error action_error(const ActionCall& call, const std::string& what) {
  std::string where =
      call.at.line > 0 ? std::to_string(call.at.line) + ":" + std::to_string(call.at.column) + ": " : "";
  return input_error(where + action_info(call.kind).name + ": " + what);
}

bool one_of(DomainKind k, std::initializer_list<DomainKind> kinds) {
  for (DomainKind x : kinds)
    if (k == x) return true;
  return false;
}

// Spreads the arguments into the Op's typed slots, keeping their catalogue order.
Status unpack(const ActionCall& call, Op& op, const PiecesBackend* backend) {
  int nn = 0, nv = 0, nf = 0, nd = 0;
  for (const Value& v : call.args) {
    if (const double* x = std::get_if<double>(&v)) {
      if (nn < 7) op.num[nn++] = *x;
    } else if (const Vec3* p = std::get_if<Vec3>(&v)) {
      if (nv < 3) op.vec[nv++] = *p;
    } else if (const bool* b = std::get_if<bool>(&v)) {
      if (nf < 2) op.flag[nf++] = *b;
    } else {
      const auto& doms = std::get<std::vector<DomainSpec>>(v);
      if (doms.empty()) return action_error(call, "a domain argument is empty");
      Result<Domain> d = Domain::compile(doms.front(), backend);
      if (!d) return d.error();
      (nd++ == 0 ? op.dom : op.dom2) = std::move(d.value());
    }
  }
  return {};
}

float fl(double x) { return static_cast<float>(x); }

Status check_and_prepare(Op& op, double dt) {
  using K = ActionKind;
  using D = DomainKind;
  const ActionCall& call = *op.call;
  switch (op.kind) {
    case K::Gravity:
      for (int i = 0; i < 3; ++i) op.f[i] = fl(op.vec[0][i] * dt);
      break;
    case K::Damping:
    case K::RotDamping:
      // Linear in dt, as the API: v *= 1 - (1 - d) dt, not pow(d, dt).
      for (int i = 0; i < 3; ++i) op.f[i] = fl(1 - (1 - op.vec[0][i]) * dt);
      op.f[3] = fl(op.num[0] * op.num[0]);
      op.f[4] = fl(op.num[1] * op.num[1]);
      break;
    case K::Move:
      op.f[0] = fl(dt);
      break;
    case K::Bounce:
      if (op.backend) break;
      if (!one_of(op.dom.kind, {D::Triangle, D::Rectangle, D::Disc, D::Plane, D::Sphere, D::Box}))
        return action_error(call, std::string("cannot bounce off a ") + domain_info(op.dom.kind).name);
      op.f[0] = fl(1 - op.num[0]);
      op.f[1] = fl(op.num[1]);
      op.f[2] = fl(op.num[2] * op.num[2]);
      op.f[3] = fl(dt);
      for (int i = 0; i < 3; ++i) op.f[4 + i] = fl(op.dom.n[i]);
      op.f[7] = fl(op.dom.d);
      break;
    case K::Avoid:
      if (!one_of(op.dom.kind, {D::Triangle, D::Rectangle, D::Disc, D::Plane, D::Sphere}))
        return action_error(call, std::string("cannot avoid a ") + domain_info(op.dom.kind).name);
      break;
    case K::Explosion:
      if (!(op.num[2] > 0)) return action_error(call, "sigma must be positive");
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
  using K = ActionKind;
  return k == K::Gravitate || k == K::MatchVelocity || k == K::MatchRotVelocity || k == K::Follow ||
         k == K::Source || k == K::Vertex || k == K::Sort;
}

}  // namespace

Result<Op> compile_op(const ActionCall& call, double dt, bool pieces_group, const PiecesBackend* backend) {
  using K = ActionKind;
  Op op;
  op.kind = call.kind;
  op.call = &call;
  Status s = unpack(call, op, backend);
  if (!s) return s.error();
  // The pieces group's Bounce, Sink and Move are the backend's; its Source and Vertex
  // are flagged too, so that check_and_prepare() rejects them.
  op.backend = pieces_group && (call.kind == K::Bounce || call.kind == K::Sink || call.kind == K::Move ||
                                call.kind == K::Source || call.kind == K::Vertex);
  op.per_particle = !op.backend && !is_group_op(call.kind);
  op.kills = call.kind == K::KillOld || call.kind == K::Sink || call.kind == K::SinkVelocity;
  s = check_and_prepare(op, dt);
  if (!s) return s.error();
  if (op.backend && backend != nullptr) {
    Status v = backend->validate(call);
    if (!v) return v.error();
  }
  return op;
}

}  // namespace shardkit::sim::detail
