#include "parts_backend.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "action_params.h"
#include "contacts/convex_parts.h"
#include "crack_neighbours.h"
#include "domain_mesh.h"
#include "domains.h"
#include "particles.h"

namespace shardkit::sim::detail {
namespace {

constexpr std::size_t kExtraArrays = 7;  // position (double) x y z, orientation x y z w

// The domain as a static collider; a piece meets it with the Bounce's friction and
// resilience (fric_min_vel has no part: Bullet's friction stops slow slides itself).
void add_collider(ContactWorld& world, const BounceParams& p) {
  using K = DomainKind;
  const Domain& d = p.domain;
  const Surface surface{p.friction, p.resilience};
  switch (d.kind) {
    case K::Plane: world.add_plane(d.p0, d.n, surface); break;
    case K::Box: world.add_box(d.p0, d.p1, surface); break;
    case K::Sphere: world.add_sphere(d.p0, d.r_out, surface); break;
    case K::Cylinder: world.add_cylinder(d.p0, d.u, d.r_out, surface); break;
    case K::Cone: world.add_cone(d.p0, d.u, d.r_out, surface); break;
    default: {
      // The flat kinds: their mesh, two-sided.
      const Scenery s = domain_scenery(d, "", {}, 1);
      world.add_triangles(s.mesh.positions, s.mesh.triangles, surface);
    }
  }
}

}  // namespace

PartsBackend::PartsBackend(const PartsScene& scene, const ContactOptions* contacts, unsigned threads) {
  Vec3 lo{HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi{-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
  for (const Part& p : scene.parts) {
    Body b;
    b.shape = rigid_shape(p);
    b.state.position = p.centre_of_mass;
    bodies_.push_back(std::move(b));
    names_.push_back(p.name);
    for (const Vec3& v : p.mesh.positions)  // relative to the centre of mass
      lo = min_each(lo, p.centre_of_mass + v), hi = max_each(hi, p.centre_of_mass + v);
  }
  if (lo.x <= hi.x) scene_centre_ = (lo + hi) * 0.5, scene_extent_ = std::max(length(hi - lo), 1e-6);
  if (!contacts) return;
  ContactSettings settings;
  settings.friction = contacts->friction;
  settings.restitution = contacts->restitution;
  settings.sleeping = contacts->sleeping;
  settings.glue_strength = contacts->glue;
  settings.crush_strength = contacts->crush;
  settings.threads = threads;
  contacts_ = std::make_unique<ContactWorld>(settings);
  for (std::size_t i = 0; i < bodies_.size(); ++i)
    contacts_->add_piece(bodies_[i].shape, bodies_[i].state,
                         convex_parts(scene.parts[i].mesh, bodies_[i].shape.volume, bodies_[i].shape.hull));
  // Glue along fracture's neighbours; a file from before it wrote them has none, and
  // gets them from its cap faces.
  const bool listed = std::any_of(scene.parts.begin(), scene.parts.end(), [](const Part& p) { return !p.neighbours.empty(); });
  std::vector<std::vector<Part::Neighbour>> derived;
  if (contacts->glue > 0 && !listed) derived = crack_neighbours(scene);
  for (std::size_t i = 0; i < scene.parts.size(); ++i)
    for (const Part::Neighbour& n : listed || derived.empty() ? scene.parts[i].neighbours : derived[i])
      if (static_cast<std::size_t>(n.part) > i) contacts_->add_bond(i, static_cast<std::size_t>(n.part), n.area);
  for (const Scenery& s : scene.scenery) contacts_->add_triangles(s.mesh.positions, s.mesh.triangles, {}, true);
  start_clusters_ = contacts_->cluster_sizes();
}

Status PartsBackend::init_group(ParticleGroup& g) {
  extra_base_ = g.extra.size();
  g.extra.resize(extra_base_ + kExtraArrays);
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    ParticleInit init;
    init.position = bodies_[i].state.position;
    init.mass = bodies_[i].shape.mass;
    init.size = 2 * bodies_[i].shape.radius;
    g.append(init);
    write(g, g.size() - 1, bodies_[i].state);
  }
  return {};
}

PartsBackend::~PartsBackend() = default;

Status PartsBackend::check_bounce(const BounceParams& p) const {
  using K = DomainKind;
  const K kind = p.domain.kind;
  const bool surface = kind == K::Plane || kind == K::Box || kind == K::Sphere || kind == K::Cylinder ||
                       kind == K::Cone || kind == K::Disc || kind == K::Rectangle || kind == K::Triangle;
  if (contacts_ && !surface)
    return input_error("pieces collide with Plane, Box, Sphere, Cylinder, Cone, Disc, Rectangle and Triangle "
                       "domains; this one has no surface to land on");
  if (!contacts_ && kind != K::Plane)
    return input_error("pieces bounce off Plane domains only without contacts (their convex hulls against the "
                       "plane); 'contacts 1' makes every surface domain a collider");
  return {};
}

RigidState PartsBackend::read(const ParticleGroup& g, std::size_t i) const {
  const auto& e = g.extra;
  const std::size_t b = extra_base_;
  RigidState s;
  s.position = {e[b][i], e[b + 1][i], e[b + 2][i]};
  // Another action (RandomDisplace, Restore) may have moved the float position.
  const Vec3 stored = g.pos.get(i);
  if (static_cast<float>(s.position.x) != static_cast<float>(stored.x) ||
      static_cast<float>(s.position.y) != static_cast<float>(stored.y) ||
      static_cast<float>(s.position.z) != static_cast<float>(stored.z))
    s.position = stored;
  s.orientation = {e[b + 3][i], e[b + 4][i], e[b + 5][i], e[b + 6][i]};
  s.velocity = g.vel.get(i);
  s.angular_velocity = g.rvel.get(i);
  return s;
}

void PartsBackend::write(ParticleGroup& g, std::size_t i, const RigidState& s) {
  auto& e = g.extra;
  const std::size_t b = extra_base_;
  e[b][i] = s.position.x, e[b + 1][i] = s.position.y, e[b + 2][i] = s.position.z;
  e[b + 3][i] = s.orientation.x, e[b + 4][i] = s.orientation.y, e[b + 5][i] = s.orientation.z;
  e[b + 6][i] = s.orientation.w;
  g.pos.set(i, s.position);
  g.vel.set(i, s.velocity);
  g.rvel.set(i, s.angular_velocity);
  bodies_[g.id[i]].state = s;  // what surface_*() and snapshots read
}

void PartsBackend::bounce(ParticleGroup& g, const BounceParams& p, const StepContext& ctx) {
  // The domain is remembered from its first step on, to be shown in the output; with
  // contacts it is a static collider from then on, and the world resolves the
  // contacts in Move.
  const std::uint64_t key = std::uint64_t{ctx.group} << 32 | ctx.action;
  const bool first = std::find(colliders_added_.begin(), colliders_added_.end(), key) == colliders_added_.end();
  if (first) {
    colliders_added_.push_back(key);
    collider_domains_.push_back(p.domain);
    if (contacts_) add_collider(*contacts_, p);
  }
  if (contacts_) return;
  const Vec3 point = p.domain.p0, normal = p.domain.n;  // the Plane's point and unit normal
  for (std::size_t i = 0; i < g.size(); ++i) {
    Body& body = bodies_[g.id[i]];
    RigidState s = read(g, i);
    // Approaches slower than about what this step's accelerations added are resting
    // contact, not impacts.
    const double resting = 2 * length(s.velocity - body.last_velocity) + 1e-9;
    if (bounce_on_plane(body.shape, s, point, normal, p.friction, p.resilience, p.fric_min_vel, resting, ctx.dt))
      write(g, i, s);
  }
}

void PartsBackend::sink(ParticleGroup& g, const SinkParams& p, const StepContext& ctx,
                        std::vector<std::uint8_t>& dead) {
  const Domain& domain = p.domain;
  for (std::size_t i = 0; i < g.size(); ++i) {
    const Body& body = bodies_[g.id[i]];
    const RigidState s = read(g, i);
    // A piece sinks when its whole hull is on the sinking side, so it never
    // disappears while still visibly outside.
    bool all = !body.shape.hull.empty();
    Draws draws(ctx.key(), g.id[i]);
    for (const Vec3& h : body.shape.hull) {
      const Vec3 x = s.position + rotate_by_matrix(s.orientation, h);
      if (domain.contains(x, draws) != p.kill_inside) {
        all = false;
        break;
      }
    }
    if (all) {
      dead[i] = 1;
      bodies_[g.id[i]].state = s;
      bodies_[g.id[i]].alive = false;
    }
  }
}

std::vector<Scenery> PartsBackend::colliders() const {
  std::vector<Scenery> out;
  for (std::size_t i = 0; i < collider_domains_.size(); ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "collider_%03zu", i);
    out.push_back(domain_scenery(collider_domains_[i], name, scene_centre_, 20 * scene_extent_));
  }
  return out;
}

void PartsBackend::move_in_contact(ParticleGroup& g, const StepContext& ctx) {
  // Pieces an action removed since the last step leave the world.
  std::vector<std::uint8_t> present(bodies_.size(), 0);
  for (std::size_t i = 0; i < g.size(); ++i) present[g.id[i]] = 1;
  for (std::size_t id = 0; id < bodies_.size(); ++id)
    if (!present[id]) contacts_->remove_piece(id);
  for (std::size_t i = 0; i < g.size(); ++i) {
    const RigidState s = read(g, i);
    contacts_->set_velocities(g.id[i], s.velocity, s.angular_velocity);
  }
  contacts_->step(ctx.dt);
  for (std::size_t i = 0; i < g.size(); ++i) {
    write(g, i, contacts_->state(g.id[i]));
    bodies_[g.id[i]].last_velocity = bodies_[g.id[i]].state.velocity;
  }
}

void PartsBackend::move(ParticleGroup& g, const MoveParams& p, const StepContext& ctx) {
  if (contacts_) return move_in_contact(g, ctx);
  for (std::size_t i = 0; i < g.size(); ++i) {
    RigidState s = read(g, i);
    if (p.move_velocity) s.position = s.position + s.velocity * ctx.dt;
    if (p.move_rotational_velocity) s.orientation = integrate(s.orientation, s.angular_velocity, ctx.dt);
    write(g, i, s);
    bodies_[g.id[i]].last_velocity = s.velocity;
  }
}

void PartsBackend::sync_from(const ParticleGroup& g) {
  // Pieces that any action removed (Sink, KillOld) stop emitting and stay put.
  for (Body& b : bodies_) b.alive = false;
  for (std::size_t i = 0; i < g.size(); ++i) {
    bodies_[g.id[i]].state = read(g, i);
    bodies_[g.id[i]].alive = true;
  }
}

bool PartsBackend::in_whole_cluster(std::size_t i) const {
  return contacts_ && start_clusters_[i] > 1 && contacts_->cluster_size(i) == start_clusters_[i];
}

bool PartsBackend::qualifies(std::size_t i, const PiecesFilter& which) const {
  const Body& b = bodies_[i];
  return b.alive && length(b.state.velocity) > which.min_speed && !b.shape.cumulative_area.empty() &&
         (which.intact || !in_whole_cluster(i));
}

double PartsBackend::surface_size(const PiecesFilter& which) const {
  double area = 0;
  for (std::size_t i = 0; i < bodies_.size(); ++i)
    if (qualifies(i, which)) area += bodies_[i].shape.cumulative_area.back();
  return area;
}

bool PartsBackend::surface_generate(const PiecesFilter& which, Draws& draws, Vec3& out) const {
  const double total = surface_size(which);
  if (total <= 0) return false;
  double target = draws.uniform() * total;
  const Body* chosen = nullptr;
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    if (!qualifies(i, which)) continue;
    chosen = &bodies_[i];  // the last qualifying one takes what rounding leaves over
    const double area = chosen->shape.cumulative_area.back();
    if (target < area) break;
    target -= area;
  }
  const Vec3 local = surface_point(chosen->shape, draws.uniform(), draws.uniform(), draws.uniform());
  out = chosen->state.position + rotate_by_matrix(chosen->state.orientation, local);
  return true;
}

bool PartsBackend::surface_contains(const PiecesFilter&, Vec3) const { return false; }

void PartsBackend::snapshot_into(Track& track) const {
  if (track.pieces.empty())
    for (const std::string& n : names_) track.pieces.push_back({n, {}, {}});
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    track.pieces[i].translation.push_back(bodies_[i].state.position);
    track.pieces[i].rotation.push_back(bodies_[i].state.orientation);
  }
}

}  // namespace shardkit::sim::detail
