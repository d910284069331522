// The per-particle actions: each reads and writes only its own particle, so the
// engine may run them fused over chunks and split chunks across threads with the
// same bits (randomness is keyed by particle id, see rng.h). The hot ones (Gravity,
// Damping, Bounce on a plane, Move) are flat float loops that vectorise; the rest
// compute in double.
#include <algorithm>
#include <cmath>

#include "actions.h"
#include "catalogue.h"

namespace shardkit::sim::detail {
namespace {

using K = ActionKind;

// ---- velocity (hot paths in float) ----
// These take raw pointers already offset to the chunk and compute every candidate
// value before a plain select, so GCC if-converts and vectorises them (with a branch
// around a possibly trapping expression it would not). HOT_LOOP adds an AVX2 clone
// picked at load time; with FMA contraction off, both clones do the same IEEE
// operations in the same order, so the bits are the same on either.
// Not under ThreadSanitizer: its instrumented ifunc resolvers run before TSan starts
// and crash the program at load time.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(__SANITIZE_THREAD__)
#define HOT_LOOP __attribute__((target_clones("avx2", "default")))
#else
#define HOT_LOOP
#endif

HOT_LOOP void gravity(const GravityParams& p, ParticleGroup& g, std::size_t b, std::size_t e) {
  float* __restrict vx = g.vel.x.data() + b;
  float* __restrict vy = g.vel.y.data() + b;
  float* __restrict vz = g.vel.z.data() + b;
  const float gx = p.dv[0], gy = p.dv[1], gz = p.dv[2];
  const std::size_t n = e - b;
  for (std::size_t i = 0; i < n; ++i) {
    vx[i] += gx;
    vy[i] += gy;
    vz[i] += gz;
  }
}

// Damping and RotDamping: scale each component when min^2 <= |v|^2 <= max^2.
// Outside the band the factor is 1, and x * 1 is x exactly.
HOT_LOOP void damping(const DampingParams& p, Channel3& c, std::size_t b, std::size_t e) {
  float* __restrict x = c.x.data() + b;
  float* __restrict y = c.y.data() + b;
  float* __restrict z = c.z.data() + b;
  const float fx = p.scale[0], fy = p.scale[1], fz = p.scale[2], lo = p.min2, hi = p.max2;
  const std::size_t n = e - b;
  for (std::size_t i = 0; i < n; ++i) {
    float s = x[i] * x[i] + y[i] * y[i] + z[i] * z[i];
    bool in = (s >= lo) & (s <= hi);
    float kx = in ? fx : 1.0f, ky = in ? fy : 1.0f, kz = in ? fz : 1.0f;
    x[i] *= kx;
    y[i] *= ky;
    z[i] *= kz;
  }
}

HOT_LOOP void move_arrays(float* __restrict px, float* __restrict py, float* __restrict pz, const float* __restrict vx,
                 const float* __restrict vy, const float* __restrict vz, float dt, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    px[i] += vx[i] * dt;
    py[i] += vy[i] * dt;
    pz[i] += vz[i] * dt;
  }
}

void move_channel(Channel3& p, const Channel3& v, float dt, std::size_t b, std::size_t e) {
  move_arrays(p.x.data() + b, p.y.data() + b, p.z.data() + b, v.x.data() + b, v.y.data() + b, v.z.data() + b, dt,
              e - b);
}

// Move: semi-implicit Euler with the velocity the earlier actions left. The age
// (+dt) is the group's move counter (particles.h).
void move(const MoveParams& p, ParticleGroup& g, std::size_t b, std::size_t e) {
  if (p.move_rotational_velocity) move_channel(g.up, g.rvel, p.dt, b, e);
  if (p.move_velocity) move_channel(g.pos, g.vel, p.dt, b, e);
}

// Bounce on a plane, branch-free so it vectorises: the API's response where p and
// p + v dt lie strictly on opposite sides (particle-api.md, Bounce). The factors
// are BounceParams::plane.

// The side of p + v dt is n.p - d + (n.v) dt: the same test as n.(p + v dt) - d up
// to rounding, with n.v shared with the response.
HOT_LOOP void bounce_plane_arrays(const float* __restrict px, const float* __restrict py, const float* __restrict pz,
                         float* __restrict vx, float* __restrict vy, float* __restrict vz, const PlaneBounce k,
                         std::size_t n) {
  const float rx = k.nx * k.res, ry = k.ny * k.res, rz = k.nz * k.res;
  for (std::size_t i = 0; i < n; ++i) {
    float u = vx[i], v = vy[i], w = vz[i];
    float d0 = k.nx * px[i] + k.ny * py[i] + k.nz * pz[i] - k.d;
    float vn = u * k.nx + v * k.ny + w * k.nz;
    float d1 = d0 + vn * k.dt;
    // Quiet comparisons (no trap on NaN) keep the loop free of branches.
    bool hit = (__builtin_isgreater(d0, 0.0f) & __builtin_isless(d1, 0.0f)) |
               (__builtin_isless(d0, 0.0f) & __builtin_isgreater(d1, 0.0f));
    float tx = u - vn * k.nx, ty = v - vn * k.ny, tz = w - vn * k.nz;
    float f = __builtin_islessequal(tx * tx + ty * ty + tz * tz, k.cut2) ? 1.0f : k.keep;
    float bx = tx * f - vn * rx, by = ty * f - vn * ry, bz = tz * f - vn * rz;
    vx[i] = hit ? bx : u;
    vy[i] = hit ? by : v;
    vz[i] = hit ? bz : w;
  }
}

void bounce_plane(const BounceParams& p, ParticleGroup& g, std::size_t b, std::size_t e) {
  bounce_plane_arrays(g.pos.x.data() + b, g.pos.y.data() + b, g.pos.z.data() + b, g.vel.x.data() + b,
                      g.vel.y.data() + b, g.vel.z.data() + b, p.plane, e - b);
}

// The API's bounce response for a unit normal n at the hit point.
Vec3 respond(const BounceParams& p, Vec3 v, Vec3 n) {
  Vec3 vn = n * dot(v, n);
  Vec3 vt = v - vn;
  double f = dot(vt, vt) <= p.fric_min_vel * p.fric_min_vel ? 1.0 : 1.0 - p.friction;
  return vt * f - vn * p.resilience;
}

// Where a planar patch is crossed by p -> p + w, strictly, inside the patch: the
// fraction of w, or -1.
double cross_patch(const Domain& dom, Vec3 p, Vec3 w) {
  double d0 = dot(dom.n, p) - dom.d;
  double d1 = dot(dom.n, p + w) - dom.d;
  if (!((d0 > 0 && d1 < 0) || (d0 < 0 && d1 > 0))) return -1;
  double s = d0 / (d0 - d1);
  return dom.patch_contains(p + w * s) ? s : -1;
}

// Fraction of p -> p + w where it crosses the sphere of radius R, entering
// (smaller root) or leaving (larger root), or -1.
double cross_sphere(Vec3 c, double R, Vec3 p, Vec3 w, bool leaving) {
  Vec3 m = p - c;
  double a = dot(w, w), bh = dot(m, w), cc = dot(m, m) - R * R;
  double disc = bh * bh - a * cc;
  if (!(a > 0) || disc < 0) return -1;
  double sq = std::sqrt(disc);
  double s = leaving ? (-bh + sq) / a : (-bh - sq) / a;
  return std::clamp(s, 0.0, 1.0);
}

bool in_box(const Domain& d, Vec3 p) {
  return p.x >= d.p0.x && p.y >= d.p0.y && p.z >= d.p0.z && p.x <= d.p1.x && p.y <= d.p1.y && p.z <= d.p1.z;
}

// The box face p -> p + w crosses (0, 1, 2 = x, y, z), or -1. Entering: the axis
// whose slab is entered last; leaving: the one left first. Only that axis's
// component is reflected (the API flips all three when entering).
int box_face(const Domain& d, Vec3 p, Vec3 w, bool leaving) {
  int best = -1;
  double best_t = leaving ? 2.0 : -1.0;
  for (int a = 0; a < 3; ++a) {
    double lo = d.p0[a], hi = d.p1[a], q = leaving ? p[a] + w[a] : p[a];
    if (q >= lo && q <= hi) continue;  // this axis is not crossed
    if (w[a] == 0) continue;
    double face = q < lo ? lo : hi;
    double t = (face - p[a]) / w[a];
    if (leaving ? t < best_t : t > best_t) {
      best_t = t;
      best = a;
    }
  }
  return best;
}

void bounce_general(const BounceParams& bp, ParticleGroup& g, std::size_t b, std::size_t e, double dt) {
  const Domain& dom = bp.domain;
  for (std::size_t i = b; i < e; ++i) {
    Vec3 p = g.pos.get(i), v = g.vel.get(i), w = v * dt;
    Vec3 n;
    if (dom.kind == DomainKind::Sphere) {
      double r0 = length(p - dom.p0), r1 = length(p + w - dom.p0);
      bool leaving = r0 <= dom.r_out && r1 > dom.r_out;
      if (!leaving && !(r0 > dom.r_out && r1 <= dom.r_out)) continue;
      double s = cross_sphere(dom.p0, dom.r_out, p, w, leaving);
      if (s < 0) continue;
      n = normalized(p + w * s - dom.p0);  // the normal at the hit point, not at p
      if (length(n) == 0) continue;
    } else if (dom.kind == DomainKind::Box) {
      bool in0 = in_box(dom, p), in1 = in_box(dom, p + w);
      if (in0 == in1) continue;
      int a = box_face(dom, p, w, in0);
      if (a < 0) continue;
      n = {};
      n[a] = 1;
    } else {
      if (cross_patch(dom, p, w) < 0) continue;
      n = dom.n;
    }
    g.vel.set(i, respond(bp, v, n));
  }
}

// Avoid: if the particle would hit the surface within look_ahead, turn v toward the
// escape direction by magnitude dt / (t^2 + epsilon), t the time to the hit, keeping
// the speed.
void avoid(const AvoidParams& ap, ParticleGroup& g, std::size_t b, std::size_t e, double dt) {
  const Domain& dom = ap.domain;
  const double mag_dt = ap.magnitude * dt, eps = ap.epsilon, look = ap.look_ahead;
  for (std::size_t i = b; i < e; ++i) {
    Vec3 p = g.pos.get(i), v = g.vel.get(i);
    double vm = length(v);
    if (!(vm > 0)) continue;
    Vec3 vhat = v / vm, escape;
    double t;
    if (dom.kind == DomainKind::Sphere) {
      Vec3 L = dom.p0 - p;
      double tca = dot(L, vhat), d2 = dot(L, L) - tca * tca, R2 = dom.r_out * dom.r_out;
      if (tca < 0 || d2 > R2 || dot(L, L) <= R2) continue;  // moving away, missing, or inside
      double dist = tca - std::sqrt(R2 - d2);
      t = dist / vm;
      if (t > look) continue;
      Vec3 side = p + vhat * tca - dom.p0;  // from the centre to the closest approach
      if (length(side) == 0) {              // head-on: any side will do, pick one deterministically
        Vec3 a, c;
        orthonormal_basis(vhat, a, c);
        side = a;
      }
      escape = normalized(side);
    } else {
      double s = cross_patch(dom, p, v * look);
      if (s < 0) continue;
      t = s * look;
      escape = dot(dom.n, p) - dom.d > 0 ? dom.n : -dom.n;
    }
    Vec3 steer = vhat + escape * (mag_dt / (t * t + eps));
    double sl = length(steer);
    if (sl > 0) g.vel.set(i, steer * (vm / sl));
  }
}

// Inverse-square pull of v toward `to` (a vector from the particle), skipped at the
// centre itself (the API's NaN).
void inverse_square(ParticleGroup& g, std::size_t i, Vec3 to, double mag_dt, double eps, double max_r) {
  double r = length(to);
  if (!(r > 0) || !(r < max_r)) return;
  g.vel.set(i, g.vel.get(i) + to / r * (mag_dt / (r * r + eps)));
}

void orbit_point(const OrbitPointParams& p, ParticleGroup& g, std::size_t b, std::size_t e, double dt) {
  for (std::size_t i = b; i < e; ++i)
    inverse_square(g, i, p.center - g.pos.get(i), p.magnitude * dt, p.epsilon, p.max_radius);
}

void orbit_line(const OrbitLineParams& p, ParticleGroup& g, std::size_t b, std::size_t e, double dt) {
  Vec3 axis = normalized(p.axis);
  for (std::size_t i = b; i < e; ++i) {
    Vec3 w = g.pos.get(i) - p.point;
    Vec3 to_line = axis * dot(w, axis) - w;  // perpendicular, toward the line
    inverse_square(g, i, to_line, p.magnitude * dt, p.epsilon, p.max_radius);
  }
}

void explosion(const OpRun& r, ParticleGroup& g, std::size_t b, std::size_t e) {
  const auto& p = r.op->get<ExplosionParams>();
  const double mag_dt = p.magnitude * r.ctx.dt, sigma = p.sigma, eps = p.epsilon;
  const double norm = 1.0 / (sigma * std::sqrt(2 * 3.14159265358979323846));
  for (std::size_t i = b; i < e; ++i) {
    Vec3 d = g.pos.get(i) - p.center;
    double dist = length(d);
    if (!(dist > 0)) continue;  // a particle at the centre has no direction
    double front = r.radius - dist;
    double G = std::exp(-front * front / (2 * sigma * sigma)) * norm;
    g.vel.set(i, g.vel.get(i) + d / dist * (mag_dt * G / (dist * dist + eps)));
  }
}

void vortex(const VortexParams& p, ParticleGroup& g, std::size_t b, std::size_t e, double dt) {
  const Vec3 tip = p.tip, axis = p.axis;
  const double tight = p.tightness, max_r = p.max_radius, in_s = p.in_speed, up_s = p.up_speed, around = p.around_speed;
  const double len2 = dot(axis, axis);
  if (!(len2 > 0)) return;
  const Vec3 ahat = axis / std::sqrt(len2);
  for (std::size_t i = b; i < e; ++i) {
    Vec3 x = g.pos.get(i);
    double a = dot(x - tip, axis) / len2;
    if (a < 0 || a > 1) continue;
    Vec3 r_in = tip + axis * a - x;  // toward the axis
    double r = length(r_in);
    if (r >= max_r) continue;
    Vec3 rhat = r > 0 ? r_in / r : Vec3{};
    double per_mass = dt / g.mass[i];
    if (r > std::pow(a, tight) * max_r)
      g.vel.set(i, g.vel.get(i) + rhat * (in_s * per_mass));
    else  // inside the funnel the API replaces v
      g.vel.set(i, (ahat * up_s + cross(ahat, rhat) * around) * per_mass);
  }
}

// ---- random actions: one Draws stream per particle and action ----

template <class F>
void with_draws(const OpRun& r, ParticleGroup& g, std::size_t b, std::size_t e, F&& f) {
  for (std::size_t i = b; i < e; ++i) {
    Draws d(r.key, g.id[i]);
    f(i, d);
  }
}

// Jet: accelerate by a draw from `acceleration` where `domain` contains the particle.
void jet(const OpRun& r, ParticleGroup& g, std::size_t b, std::size_t e) {
  const auto& p = r.op->get<JetParams>();
  const double dt = r.ctx.dt;
  with_draws(r, g, b, e, [&](std::size_t i, Draws& d) {
    if (!p.domain.contains(g.pos.get(i), d)) return;
    Vec3 x = p.acceleration.generate(d);
    if (is_finite(x)) g.vel.set(i, g.vel.get(i) + x * dt);
  });
}

void random_action(const OpRun& r, ParticleGroup& g, std::size_t b, std::size_t e) {
  const Op& op = *r.op;
  const Domain& domain = op.get<RandomParams>().domain;
  const double dt = r.ctx.dt;
  with_draws(r, g, b, e, [&](std::size_t i, Draws& d) {
    Vec3 x = domain.generate(d);
    if (!is_finite(x)) return;
    switch (op.kind) {
      case K::RandomAccel: g.vel.set(i, g.vel.get(i) + x * dt); break;
      case K::RandomDisplace: g.pos.set(i, g.pos.get(i) + x * dt); break;
      case K::RandomVelocity: g.vel.set(i, x); break;
      case K::RandomRotVelocity: g.rvel.set(i, x); break;
      default: break;
    }
  });
}

// ---- targets, clamps, vertex B ----

void speed_clamp(const SpeedClampParams& p, ParticleGroup& g, std::size_t b, std::size_t e) {
  for (std::size_t i = b; i < e; ++i) {
    Vec3 v = g.vel.get(i);
    double s = length(v);
    if (!(s > 0)) continue;  // zero stays zero
    if (s < p.min_speed) g.vel.set(i, v * (p.min_speed / s));
    else if (s > p.max_speed) g.vel.set(i, v * (p.max_speed / s));
  }
}

void toward(Channel3& c, Vec3 target, double k, std::size_t b, std::size_t e) {
  for (std::size_t i = b; i < e; ++i) {
    Vec3 x = c.get(i);
    c.set(i, x + (target - x) * k);
  }
}

void toward(std::vector<float>& c, double target, double k, std::size_t b, std::size_t e) {
  for (std::size_t i = b; i < e; ++i) c[i] = static_cast<float>(c[i] + (target - c[i]) * k);
}

void target(const Op& op, ParticleGroup& g, std::size_t b, std::size_t e, double dt) {
  switch (op.kind) {
    case K::TargetColor: {
      const auto& p = op.get<TargetColorParams>();
      toward(g.color, p.color, p.scale * dt, b, e);
      toward(g.alpha, p.alpha, p.scale * dt, b, e);
      break;
    }
    case K::TargetSize: {  // our particles have one size: the vector's x
      const auto& p = op.get<TargetSizeParams>();
      toward(g.psize, p.size.x, p.scale * dt, b, e);
      break;
    }
    case K::TargetVelocity:
    case K::TargetRotVelocity: {
      const auto& p = op.get<TargetVelocityParams>();
      toward(op.kind == K::TargetVelocity ? g.vel : g.rvel, p.velocity, p.scale * dt, b, e);
      break;
    }
    default: break;
  }
}

void copy_channel(Channel3& to, const Channel3& from, std::size_t b, std::size_t e) {
  std::copy(from.x.begin() + b, from.x.begin() + e, to.x.begin() + b);
  std::copy(from.y.begin() + b, from.y.begin() + e, to.y.begin() + b);
  std::copy(from.z.begin() + b, from.z.begin() + e, to.z.begin() + b);
}

void copy_vertex_b(const CopyVertexBParams& p, ParticleGroup& g, std::size_t b, std::size_t e) {
  if (p.copy_position) {
    copy_channel(g.pos_b, g.pos, b, e);
    copy_channel(g.up_b, g.up, b, e);
  }
  if (p.copy_velocity) copy_channel(g.vel_b, g.vel, b, e);
}

// The velocity change that brings x to x_b with zero velocity in time T along a
// cubic: x(s) = x + v s + A s^2 + B s^3 with x(T) = x_b, x'(T) = 0 gives
// A = (3(x_b - x) - 2 v T) / T^2, B = (v T - 2(x_b - x)) / T^3; dv = 2 A dt + 3 B dt^2.
Vec3 restore_dv(Vec3 x, Vec3 xb, Vec3 v, double T, double dt) {
  Vec3 gap = xb - x;
  Vec3 A = (gap * 3 - v * (2 * T)) / (T * T);
  Vec3 B = (v * T - gap * 2) / (T * T * T);
  return A * (2 * dt) + B * (3 * dt * dt);
}

void restore(const OpRun& r, ParticleGroup& g, std::size_t b, std::size_t e) {
  const auto& p = r.op->get<RestoreParams>();
  const double T = r.time_left, dt = r.ctx.dt;
  for (std::size_t i = b; i < e; ++i) {
    if (T <= 0) {  // time is up: snap to vertex B
      g.pos.set(i, g.pos_b.get(i));
      g.up.set(i, g.up_b.get(i));
      if (p.restore_velocity) g.vel.set(i, {});
      if (p.restore_rotational_velocity) g.rvel.set(i, {});
      continue;
    }
    if (p.restore_velocity) g.vel.set(i, g.vel.get(i) + restore_dv(g.pos.get(i), g.pos_b.get(i), g.vel.get(i), T, dt));
    if (p.restore_rotational_velocity) g.rvel.set(i, g.rvel.get(i) + restore_dv(g.up.get(i), g.up_b.get(i), g.rvel.get(i), T, dt));
  }
}

// ---- kills: mark, the engine compacts after the fused run ----

void kill_old(const OpRun& r, ParticleGroup& g, std::size_t b, std::size_t e, std::uint8_t* dead) {
  const auto& p = r.op->get<KillOldParams>();
  const double dt = r.ctx.dt;
  // Ages are multiples of dt up to one rounding; the slack keeps "age >= limit" exact
  // for a limit that is a whole number of steps.
  const double limit = p.age_limit - 1e-9 * dt;
  for (std::size_t i = b; i < e; ++i) {
    double age = static_cast<double>(r.moves - g.born[i]) * dt + g.age0[i];
    bool old = age >= limit;
    if (p.kill_less_than ? !old : old) dead[i] = 1;
  }
}

void sink(const OpRun& r, ParticleGroup& g, std::size_t b, std::size_t e, std::uint8_t* dead) {
  const auto& p = r.op->get<SinkParams>();
  const Channel3& c = r.op->kind == K::Sink ? g.pos : g.vel;
  with_draws(r, g, b, e, [&](std::size_t i, Draws& d) {
    if (p.domain.contains(c.get(i), d) == p.kill_inside) dead[i] = 1;
  });
}

}  // namespace

void run_particle_op(const OpRun& r, ParticleGroup& g, std::size_t b, std::size_t e, std::uint8_t* dead) {
  const Op& op = *r.op;
  const double dt = r.ctx.dt;
  switch (op.kind) {
    case K::Gravity: gravity(op.get<GravityParams>(), g, b, e); break;
    case K::Damping: damping(op.get<DampingParams>(), g.vel, b, e); break;
    case K::RotDamping: damping(op.get<DampingParams>(), g.rvel, b, e); break;
    case K::Move: move(op.get<MoveParams>(), g, b, e); break;
    case K::Bounce: {
      const auto& p = op.get<BounceParams>();
      if (p.domain.kind == DomainKind::Plane) bounce_plane(p, g, b, e);
      else bounce_general(p, g, b, e, dt);
      break;
    }
    case K::Avoid: avoid(op.get<AvoidParams>(), g, b, e, dt); break;
    case K::Explosion: explosion(r, g, b, e); break;
    case K::OrbitPoint: orbit_point(op.get<OrbitPointParams>(), g, b, e, dt); break;
    case K::OrbitLine: orbit_line(op.get<OrbitLineParams>(), g, b, e, dt); break;
    case K::Vortex: vortex(op.get<VortexParams>(), g, b, e, dt); break;
    case K::Jet: jet(r, g, b, e); break;
    case K::RandomAccel:
    case K::RandomDisplace:
    case K::RandomVelocity:
    case K::RandomRotVelocity: random_action(r, g, b, e); break;
    case K::SpeedClamp: speed_clamp(op.get<SpeedClampParams>(), g, b, e); break;
    case K::TargetColor:
    case K::TargetSize:
    case K::TargetVelocity:
    case K::TargetRotVelocity: target(op, g, b, e, dt); break;
    case K::CopyVertexB: copy_vertex_b(op.get<CopyVertexBParams>(), g, b, e); break;
    case K::Restore: restore(r, g, b, e); break;
    case K::KillOld: kill_old(r, g, b, e, dead); break;
    case K::Sink:
    case K::SinkVelocity: sink(r, g, b, e, dead); break;
    default: break;  // group ops never come here
  }
}

}  // namespace shardkit::sim::detail
