// The actions that need the whole group: creation (Source, Vertex), ordering (Sort),
// the n-body ones (Gravitate, MatchVelocity, MatchRotVelocity, Follow) and the
// pieces backend's rigid Bounce/Sink/Move. The engine runs each alone, between
// fused runs of per-particle actions.
#include <algorithm>
#include <cmath>
#include <numeric>

#include "actions.h"
#include "shardkit/parallel.h"

namespace shardkit::sim::detail {
namespace {

using K = ActionKind;

Vec3 finite_or_zero(Vec3 v) { return is_finite(v) ? v : Vec3{}; }

ParticleInit make_init(const SourceInit& s, Vec3 position, Draws& d) {
  ParticleInit p;
  p.position = position;
  p.velocity = finite_or_zero(s.velocity.generate(d));
  p.rot_velocity = finite_or_zero(s.rot_velocity.generate(d));
  p.up = finite_or_zero(s.up.generate(d));
  p.color = s.color;
  p.alpha = s.alpha;
  p.size = s.size;
  p.age = s.age;
  p.mass = s.mass;
  return p;
}

// floor(rate dt) particles, plus one with probability of the fraction. That draw is
// the group's, keyed by step and action, so it does not depend on any particle.
void source(const OpRun& r, ParticleGroup& g, const SourceInit& s) {
  const auto& p = r.op->get<SourceParams>();
  double expected = p.rate * r.ctx.dt;
  if (!(expected > 0)) return;
  double whole = std::floor(expected);
  Draws group_draws(r.key, kGroupDraw);
  double count = whole + (group_draws.uniform() < expected - whole ? 1 : 0);
  std::size_t n = static_cast<std::size_t>(std::min(count, static_cast<double>(g.room())));
  for (std::size_t k = 0; k < n; ++k) {
    Draws d(r.key, g.next_id);  // a new particle's draws are keyed by its (future) id
    Vec3 x = p.domain.generate(d);
    if (!is_finite(x)) return;  // nothing to emit from (a Pieces domain with no fast piece)
    g.append(make_init(s, x, d));
  }
}

// Exactly one particle per call (the API's in-list Vertex adds one with probability dt).
void vertex(const OpRun& r, ParticleGroup& g, const SourceInit& s) {
  if (g.room() == 0) return;
  Draws d(r.key, g.next_id);
  g.append(make_init(s, r.op->get<VertexParams>().position, d));
}

// By distance along `look` from `eye`: back to front (for blending) unless
// front_to_back. Stable, so ties keep creation order.
void sort(const OpRun& r, ParticleGroup& g) {
  const auto& p = r.op->get<SortParams>();
  std::size_t n = g.size();
  std::vector<double> key(n);
  for (std::size_t i = 0; i < n; ++i) key[i] = dot(g.pos.get(i) - p.eye, p.look);
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  if (p.front_to_back)
    std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return key[a] < key[b]; });
  else
    std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return key[a] > key[b]; });
  g.permute(order);
}

// Inverse-square weight of a pair within max_radius; 0 outside it or at distance 0.
double pair_weight(Vec3 d, double mag_dt, double eps, double max_r, double& r) {
  r = length(d);
  if (!(r > 0) || !(r < max_r)) return 0;
  return mag_dt / (r * r + eps);
}

// Gravitate: v_i += sum_j d^ magnitude dt / (|d|^2 + eps). Reads positions only, so
// particles can be done in any split; each sum runs over j in index order.
void gravitate(const OpRun& r, ParticleGroup& g, const Parallel& parallel) {
  const auto& f = r.op->get<FalloffParams>();
  const double mag_dt = f.magnitude * r.ctx.dt;
  std::size_t n = g.size();
  std::vector<Vec3> p(n);
  for (std::size_t i = 0; i < n; ++i) p[i] = g.pos.get(i);
  parallel.for_blocks(n, 256, [&](std::size_t b, std::size_t e) {
    for (std::size_t i = b; i < e; ++i) {
      Vec3 dv{};
      for (std::size_t j = 0; j < n; ++j) {
        if (j == i) continue;
        Vec3 d = p[j] - p[i];
        double dist;
        double w = pair_weight(d, mag_dt, f.epsilon, f.max_radius, dist);
        if (w != 0) dv = dv + d * (w / dist);
      }
      g.vel.set(i, g.vel.get(i) + dv);
    }
  });
}

// MatchVelocity / MatchRotVelocity: v_i += sum_j (v_j - v_i) magnitude dt / (|d|^2 + eps),
// all from the velocities before the action (the API updates in place, so its result
// depends on the particles' order).
void match(const OpRun& r, ParticleGroup& g, const Parallel& parallel) {
  const auto& f = r.op->get<FalloffParams>();
  const double mag_dt = f.magnitude * r.ctx.dt;
  Channel3& c = r.op->kind == K::MatchVelocity ? g.vel : g.rvel;
  std::size_t n = g.size();
  std::vector<Vec3> p(n), v(n);
  for (std::size_t i = 0; i < n; ++i) {
    p[i] = g.pos.get(i);
    v[i] = c.get(i);
  }
  parallel.for_blocks(n, 256, [&](std::size_t b, std::size_t e) {
    for (std::size_t i = b; i < e; ++i) {
      Vec3 dv{};
      for (std::size_t j = 0; j < n; ++j) {
        if (j == i) continue;
        double dist;
        double w = pair_weight(p[j] - p[i], mag_dt, f.epsilon, f.max_radius, dist);
        if (w != 0) dv = dv + (v[j] - v[i]) * w;
      }
      c.set(i, v[i] + dv);
    }
  });
}

// Follow: each particle is pulled toward the next in order; the last is unaffected
// (the API wraps it to the first).
void follow(const OpRun& r, ParticleGroup& g) {
  const auto& f = r.op->get<FalloffParams>();
  const double mag_dt = f.magnitude * r.ctx.dt;
  std::size_t n = g.size();
  for (std::size_t i = 0; i + 1 < n; ++i) {
    Vec3 d = g.pos.get(i + 1) - g.pos.get(i);
    double dist;
    double w = pair_weight(d, mag_dt, f.epsilon, f.max_radius, dist);
    if (w != 0) g.vel.set(i, g.vel.get(i) + d * (w / dist));
  }
}

}  // namespace

void run_group_op(const OpRun& r, ParticleGroup& g, const SourceInit& s, PiecesBackend* backend, const Parallel& parallel,
                  std::vector<std::uint8_t>& dead) {
  const Op& op = *r.op;
  if (op.backend) {
    switch (op.kind) {
      case K::Bounce: backend->bounce(g, op.get<BounceParams>(), r.ctx); break;
      case K::Sink: backend->sink(g, op.get<SinkParams>(), r.ctx, dead); break;
      case K::Move: backend->move(g, op.get<MoveParams>(), r.ctx); break;
      default: break;
    }
    return;
  }
  switch (op.kind) {
    case K::Source: source(r, g, s); break;
    case K::Vertex: vertex(r, g, s); break;
    case K::Sort: sort(r, g); break;
    case K::Gravitate: gravitate(r, g, parallel); break;
    case K::MatchVelocity:
    case K::MatchRotVelocity: match(r, g, parallel); break;
    case K::Follow: follow(r, g); break;
    default: break;
  }
}

}  // namespace shardkit::sim::detail
