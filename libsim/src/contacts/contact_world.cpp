#include "contacts/contact_world.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "contacts/world_impl.h"

#include <BulletCollision/BroadphaseCollision/btDbvtBroadphase.h>
#include <BulletCollision/CollisionShapes/btConvexPolyhedron.h>

namespace shardkit::sim::detail {
namespace {

// Bullet integrates bodies whose inertia is diagonal in their local axes; ours is a
// full tensor. Its Jacobi diagonalisation gives R with tensor = R diag(I) R^T; the
// body's local frame is R.
void principal_frame(const btMatrix3x3& inertia, btMatrix3x3& axes, btVector3& moments) {
  btMatrix3x3 tensor = inertia;
  axes.setIdentity();
  tensor.diagonalize(axes, 1e-12, 32);
  moments = {tensor[0][0], tensor[1][1], tensor[2][2]};
}

btQuaternion rotation_of(const btMatrix3x3& m) {
  btQuaternion q;
  m.getRotation(q);
  return q;
}

std::unique_ptr<btConvexHullShape> hull_shape(const std::vector<Vec3>& points, const btMatrix3x3& to_frame,
                                              double margin) {
  auto shape = std::make_unique<RelativeBreaking<btConvexHullShape>>();
  for (const Vec3& p : points) shape->addPoint(to_frame * bt(p), false);
  // Bullet pads a hull by its collision margin: 0.04 units by default, whatever the
  // piece's size, which would hold pieces that far apart. With polyhedral contacts
  // (below) two hulls touch face to face and the margin is left out; against the
  // static shapes it is not, so it is kept at 0.5% of the piece's radius, within the
  // issue's 1% bound. (Shrinking the hull by the margin first made hull-hull contacts
  // sink by twice the margin.)
  shape->setMargin(margin);
  shape->recalcLocalAabb();
  // Face-on contacts get a whole manifold (separating axes and clipping) instead of one
  // point a step from GJK/EPA: stacks stand instead of creeping.
  shape->initializePolyhedralFeatures();
  return shape;
}

// The radius of the largest ball about the origin (the centre of mass) inside the hull:
// what continuous collision sweeps.
double inscribed_radius(const btConvexHullShape& hull) {
  const btConvexPolyhedron* polyhedron = hull.getConvexPolyhedron();
  double r = HUGE_VAL;
  if (polyhedron)
    for (int f = 0; f < polyhedron->m_faces.size(); ++f) r = std::min(r, -double(polyhedron->m_faces[f].m_plane[3]));
  return std::isfinite(r) && r > 0 ? r : 0;
}

btMatrix3x3 outer(const btVector3& d) {
  return {d.x() * d.x(), d.x() * d.y(), d.x() * d.z(), d.y() * d.x(), d.y() * d.y(),
          d.y() * d.z(), d.z() * d.x(), d.z() * d.y(), d.z() * d.z()};
}

btMatrix3x3 scaled(const btMatrix3x3& m, double k) {
  return {m[0][0] * k, m[0][1] * k, m[0][2] * k, m[1][0] * k, m[1][1] * k,
          m[1][2] * k, m[2][0] * k, m[2][1] * k, m[2][2] * k};
}

btMatrix3x3 add(const btMatrix3x3& a, const btMatrix3x3& b) {
  return {a[0][0] + b[0][0], a[0][1] + b[0][1], a[0][2] + b[0][2], a[1][0] + b[1][0], a[1][1] + b[1][1],
          a[1][2] + b[1][2], a[2][0] + b[2][0], a[2][1] + b[2][1], a[2][2] + b[2][2]};
}

}  // namespace

ContactWorld::Impl::~Impl() {
  for (Body& b : bodies)
    if (b.rigid && b.rigid->isInWorld()) world.removeRigidBody(b.rigid.get());
  for (auto& s : statics) world.removeCollisionObject(s.get());
}

void ContactWorld::Impl::add_static(std::unique_ptr<btCollisionShape> shape, const btTransform& where,
                                    Surface surface) {
  auto object = std::make_unique<btCollisionObject>();
  object->setCollisionShape(shape.get());
  object->setWorldTransform(where);
  // Bullet uses the product of the two sides' values; pieces carry the square root
  // of theirs (make_body), so the collider's own is the pair's over that.
  auto own = [](double pair, double pieces) {
    if (pair < 0) pair = pieces;
    return pieces > 0 ? pair / std::sqrt(pieces) : 0.0;
  };
  object->setFriction(own(surface.friction, settings.friction));
  object->setRestitution(own(surface.restitution, settings.restitution));
  // Asleep, as Bullet makes a static rigid body: the narrow phase skips its pairs with
  // sleeping pieces (a resting pile on the ground costs nothing), never those with awake ones.
  object->setActivationState(ISLAND_SLEEPING);
  world.addCollisionObject(object.get());
  static_shapes.push_back(std::move(shape));
  statics.push_back(std::move(object));
}

ContactWorld::ContactWorld(const ContactSettings& settings) : impl_(std::make_unique<Impl>(settings)) {
  impl_->world.setGravity(btVector3(0, 0, 0));
  btContactSolverInfo& solver = impl_->world.getSolverInfo();
  solver.m_numIterations = 20;
  // The broadphase tree pads every box by 0.05 units so that a body moving a little
  // keeps its leaf; pieces a tenth of a unit across then overlap three times as many
  // boxes as they touch, and each such pair is a narrow-phase test every step. Without
  // the padding (what pybullet sets too) a moved leaf is re-inserted instead: 25% less
  // time on the 1000-piece pile. A process global, like Bullet's other tunables
  // (docs/design.md); every world sets the same value.
  gDbvtMargin = 0;
}

ContactWorld::~ContactWorld() = default;

std::size_t ContactWorld::add_piece(const RigidShape& shape, const RigidState& state, const ConvexParts& parts) {
  Impl::Piece piece;
  piece.mass = shape.mass;
  piece.inertia = bt(shape.inertia);
  piece.radius = shape.radius;
  piece.size = std::cbrt(shape.volume > 0 ? shape.volume : shape.mass);
  btMatrix3x3 axes;
  principal_frame(piece.inertia, axes, piece.moments);
  piece.principal = rotation_of(axes);
  const double margin = 0.005 * shape.radius;
  const btMatrix3x3 identity = btMatrix3x3::getIdentity();
  const btMatrix3x3 to_principal = axes.transpose();  // p' = R^T p
  auto principal_hull = hull_shape(shape.hull, to_principal, margin);
  piece.inscribed = inscribed_radius(*principal_hull);
  if (parts.empty()) {
    piece.parts.push_back(hull_shape(shape.hull, identity, margin));
    piece.single = std::move(principal_hull);
  } else {
    // A non-convex piece collides through its convex parts (contacts/convex_parts.h),
    // one compound child each in the principal frame.
    piece.single_compound = std::make_unique<RelativeBreaking<btCompoundShape>>();
    const btTransform to_rest(piece.principal.inverse());
    for (const auto& part : parts) {
      piece.parts.push_back(hull_shape(part, identity, margin));
      piece.single_compound->addChildShape(to_rest, piece.parts.back().get());
    }
  }
  piece.start = state;
  piece.reported_v = piece.action_v = bt(state.velocity);
  piece.reported_w = piece.action_w = bt(state.angular_velocity);
  impl_->pieces.push_back(std::move(piece));
  impl_->piece_bonds.emplace_back();
  return impl_->pieces.size() - 1;
}

void ContactWorld::add_bond(std::size_t a, std::size_t b, double area) {
  if (impl_->settings.glue_strength <= 0 || a == b || !(area > 0)) return;
  impl_->piece_bonds[a].push_back(impl_->bonds.size());
  impl_->piece_bonds[b].push_back(impl_->bonds.size());
  impl_->bonds.push_back({std::min(a, b), std::max(a, b), area, true});
}

void ContactWorld::Impl::build_bodies() {
  built = true;
  set_contact_distance();
  std::vector<std::size_t> all(pieces.size());
  std::iota(all.begin(), all.end(), 0);
  const auto clusters = glued_components(all);
  std::vector<RigidState> states(pieces.size());
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    states[i] = pieces[i].start;
    states[i].velocity = ours(pieces[i].action_v);
    states[i].angular_velocity = ours(pieces[i].action_w);
  }
  for (const auto& members : clusters) make_body(members, states);
}

void ContactWorld::Impl::set_contact_distance() {
  // Bullet pads every broadphase box by a fixed 0.02 units so that pairs about to
  // touch meet; its contacts start at 2% of the smaller shape's size. For pieces a
  // tenth of a unit across the padding is ten times that, and most pairs the narrow
  // phase then tests are too far apart to touch. Padding each box by 1% of the
  // largest piece's size (its angular motion disc) still finds every pair of pieces
  // nearer than their contact distance (RelativeBreaking keeps it): 15% less time on
  // the 1000-piece pile. Like the tree's padding (above), a process global, which
  // every world sets from its own pieces before its first step (docs/design.md).
  double largest = 0;
  for (const Piece& p : pieces) {
    const btCollisionShape* shape = p.single ? p.single.get() : static_cast<btCollisionShape*>(p.single_compound.get());
    largest = std::max<double>(largest, shape->getAngularMotionDisc());
  }
  if (largest > 0 && std::isfinite(largest)) gContactBreakingThreshold = 0.01 * largest;
}

std::vector<std::vector<std::size_t>> ContactWorld::Impl::glued_components(const std::vector<std::size_t>& members) const {
  // Union-find over the intact bonds between living pieces; the root of a set is its
  // lowest piece, so components come out in the order of their lowest piece.
  std::vector<std::size_t> root(pieces.size());
  std::iota(root.begin(), root.end(), 0);
  auto find = [&](std::size_t x) {
    while (root[x] != x) x = root[x] = root[root[x]];
    return x;
  };
  for (std::size_t i : members)
    for (std::size_t b : piece_bonds[i]) {
      const Bond& bond = bonds[b];
      if (bond.intact && pieces[bond.a].alive && pieces[bond.b].alive) {
        const std::size_t ra = find(bond.a), rb = find(bond.b);
        root[std::max(ra, rb)] = std::min(ra, rb);
      }
    }
  std::vector<std::vector<std::size_t>> components;
  std::vector<std::size_t> component_of(pieces.size(), SIZE_MAX);
  for (std::size_t i : members) {
    if (!pieces[i].alive) continue;
    const std::size_t r = find(i);
    if (component_of[r] == SIZE_MAX) component_of[r] = components.size(), components.emplace_back();
    components[component_of[r]].push_back(i);
  }
  return components;
}

void ContactWorld::Impl::make_body(const std::vector<std::size_t>& members, const std::vector<RigidState>& states) {
  Body body;
  body.members = members;
  double mass = 0, inscribed = HUGE_VAL, radius = HUGE_VAL;
  btVector3 centre(0, 0, 0), momentum(0, 0, 0);
  for (std::size_t i : members) {
    mass += pieces[i].mass;
    centre += bt(states[i].position) * pieces[i].mass;
    momentum += bt(states[i].velocity) * pieces[i].mass;
    inscribed = std::min(inscribed, pieces[i].inscribed);
    radius = std::min(radius, pieces[i].radius);
  }
  centre /= mass;
  btTransform where;
  btVector3 moments;
  btCollisionShape* shape = nullptr;
  btVector3 angular_velocity;
  if (members.size() == 1) {
    Piece& p = pieces[members[0]];
    const RigidState& s = states[members[0]];
    where = btTransform(bt(s.orientation) * p.principal, bt(s.position));
    moments = p.moments;
    shape = p.single ? p.single.get() : static_cast<btCollisionShape*>(p.single_compound.get());
    angular_velocity = bt(s.angular_velocity);
    p.local = btTransform(p.principal.inverse());
  } else {
    // A cluster: mass properties summed about the common centre (parallel axes), its
    // principal frame from the summed tensor, each piece's parts as children.
    btMatrix3x3 inertia(0, 0, 0, 0, 0, 0, 0, 0, 0);
    btVector3 angular_momentum(0, 0, 0);
    for (std::size_t i : members) {
      const btMatrix3x3 r(bt(states[i].orientation));
      const btMatrix3x3 own = r * pieces[i].inertia * r.transpose();
      const btVector3 d = bt(states[i].position) - centre;
      const btMatrix3x3 shift = add(scaled(btMatrix3x3::getIdentity(), d.length2()), scaled(outer(d), -1));
      inertia = add(inertia, add(own, scaled(shift, pieces[i].mass)));
      angular_momentum += d.cross(bt(states[i].velocity) * pieces[i].mass) + own * bt(states[i].angular_velocity);
    }
    btMatrix3x3 axes;
    principal_frame(inertia, axes, moments);
    where = btTransform(rotation_of(axes), centre);
    body.compound = std::make_unique<RelativeBreaking<btCompoundShape>>();
    const btTransform to_body = where.inverse();
    for (std::size_t i : members) {
      pieces[i].local = to_body * btTransform(bt(states[i].orientation), bt(states[i].position));
      for (auto& part : pieces[i].parts) {
        body.compound->addChildShape(pieces[i].local, part.get());
        body.child_piece.push_back(i);
      }
    }
    shape = body.compound.get();
    angular_velocity = inertia.inverse() * angular_momentum;
  }
  btRigidBody::btRigidBodyConstructionInfo info(mass, nullptr, shape, moments);
  info.m_startWorldTransform = where;
  // Bullet multiplies the two sides' friction (and restitution): the square roots
  // make two pieces in contact meet with the values the script gave.
  info.m_friction = std::sqrt(settings.friction);
  info.m_restitution = std::sqrt(settings.restitution);
  // Asleep below these for two seconds (Bullet's deactivation time): Blender's
  // defaults for a piece of unit radius, scaled with the smallest piece's size.
  info.m_linearSleepingThreshold = 0.4 * radius;
  info.m_angularSleepingThreshold = 0.5;
  body.rigid = std::make_unique<btRigidBody>(info);
  body.rigid->setLinearVelocity(momentum / mass);
  body.rigid->setAngularVelocity(angular_velocity);
  // Continuous collision: a piece that moves more than its inscribed radius in a
  // step is swept as a ball of that radius and stopped at the first hit, so it
  // cannot tunnel through a thin wall.
  if (inscribed > 0 && std::isfinite(inscribed)) {
    body.rigid->setCcdMotionThreshold(inscribed);
    body.rigid->setCcdSweptSphereRadius(0.9 * inscribed);
  }
  if (!settings.sleeping) body.rigid->setActivationState(DISABLE_DEACTIVATION);
  const int index = static_cast<int>(bodies.size());
  for (std::size_t i : members) pieces[i].body = index;
  body.rigid->setUserIndex(index);  // contacts name the body they touched by it
  world.addRigidBody(body.rigid.get());
  bodies.push_back(std::move(body));
}

void ContactWorld::Impl::drop_body(int index) {
  Body& body = bodies[index];
  if (body.rigid) wake_neighbours(index);  // what rested on it falls
  if (body.rigid && body.rigid->isInWorld()) world.removeRigidBody(body.rigid.get());
  body.rigid.reset();
  body.compound.reset();
}

RigidState ContactWorld::Impl::piece_state(std::size_t i) const {
  const Piece& p = pieces[i];
  if (p.body < 0) {
    RigidState s = p.start;
    if (built) s.velocity = ours(p.reported_v), s.angular_velocity = ours(p.reported_w);
    return s;
  }
  const btRigidBody& rigid = *bodies[p.body].rigid;
  const btTransform where = rigid.getWorldTransform() * p.local;
  RigidState s;
  s.position = ours(where.getOrigin());
  s.orientation = ours(where.getRotation().normalized());
  const btVector3 w = rigid.getAngularVelocity();
  s.velocity = ours(rigid.getLinearVelocity() + w.cross(where.getOrigin() - rigid.getCenterOfMassPosition()));
  s.angular_velocity = ours(w);
  return s;
}

void ContactWorld::set_velocities(std::size_t piece, Vec3 velocity, Vec3 angular_velocity) {
  impl_->pieces[piece].action_v = bt(velocity);
  impl_->pieces[piece].action_w = bt(angular_velocity);
}

void ContactWorld::Impl::push_velocities() {
  for (Body& body : bodies) {
    if (!body.rigid) continue;
    btRigidBody& rigid = *body.rigid;
    // The body's velocity from its pieces' momenta after the actions.
    btVector3 v(0, 0, 0), w(0, 0, 0);
    if (body.members.size() == 1) {
      const Piece& p = pieces[body.members[0]];
      v = p.action_v, w = p.action_w;
    } else {
      double mass = 0;
      btVector3 momentum(0, 0, 0), angular(0, 0, 0);
      const btVector3 centre = rigid.getCenterOfMassPosition();
      for (std::size_t i : body.members) {
        const Piece& p = pieces[i];
        const btTransform where = rigid.getWorldTransform() * p.local;
        const btMatrix3x3 r = where.getBasis();
        mass += p.mass;
        momentum += p.action_v * p.mass;
        angular += (where.getOrigin() - centre).cross(p.action_v * p.mass) + r * p.inertia * r.transpose() * p.action_w;
      }
      v = momentum / mass;
      w = rigid.getInvInertiaTensorWorld() * angular;
    }
    const btVector3 dv = v - rigid.getLinearVelocity();
    // A sleeping body stays asleep under a steady pull (Gravity adds the same each
    // step, and its contacts took that away before it slept); a change, or a touch
    // from an awake body, wakes it.
    // (A cluster's angular velocity comes from summed moments and is a rounding error
    // away from zero under a uniform pull, hence the tolerance.)
    const bool steady = (dv - body.last_action_dv).length() <= 1e-6 * dv.length() + 1e-12 &&
                        (w - rigid.getAngularVelocity()).length() <= 1e-6 * rigid.getAngularSleepingThreshold();
    body.last_action_dv = dv;
    const bool sleeping = rigid.getActivationState() == ISLAND_SLEEPING;
    if (sleeping && steady) continue;
    if (dv.length2() == 0 && (w - rigid.getAngularVelocity()).length2() == 0) continue;
    rigid.setLinearVelocity(v);
    rigid.setAngularVelocity(w);
    // Only a sleeper is woken: activate() also restarts the time an awake body has
    // been still, and a resting body gets Gravity's pull every step.
    if (sleeping) wake(body);
  }
}

void ContactWorld::step(double dt) {
  if (!impl_->built) impl_->build_bodies();
  impl_->push_velocities();
  impl_->world.stepSimulation(dt, 0, dt);
  if (!impl_->bonds.empty()) impl_->break_bonds(dt);
  impl_->note_motion();
  for (std::size_t i = 0; i < impl_->pieces.size(); ++i) {
    Impl::Piece& p = impl_->pieces[i];
    if (p.body < 0) continue;
    const RigidState s = impl_->piece_state(i);
    p.reported_v = p.action_v = bt(s.velocity);
    p.reported_w = p.action_w = bt(s.angular_velocity);
  }
}

RigidState ContactWorld::state(std::size_t piece) const { return impl_->piece_state(piece); }

void ContactWorld::remove_piece(std::size_t piece) {
  Impl::Piece& p = impl_->pieces[piece];
  if (!p.alive) return;
  const RigidState last = impl_->piece_state(piece);
  p.alive = false;
  p.start = last;
  if (p.body < 0) return;
  const int body = p.body;
  for (std::size_t b : impl_->piece_bonds[piece]) impl_->bonds[b].intact = false;
  if (impl_->bodies[body].members.size() == 1) {
    impl_->drop_body(body);
    p.body = -1;
    return;
  }
  std::vector<RigidState> states(impl_->pieces.size());
  for (std::size_t i : impl_->bodies[body].members) states[i] = impl_->piece_state(i);
  impl_->split(body, states);
}

bool ContactWorld::asleep(std::size_t piece) const {
  const int body = impl_->pieces[piece].body;
  return body >= 0 && impl_->bodies[body].rigid->getActivationState() == ISLAND_SLEEPING;
}

std::size_t ContactWorld::piece_count() const { return impl_->pieces.size(); }

std::size_t ContactWorld::cluster_size(std::size_t piece) const {
  if (!impl_->built) return cluster_sizes()[piece];  // asking does not make the bodies
  const int body = impl_->pieces[piece].body;
  return body < 0 ? 0 : impl_->bodies[body].members.size();
}

std::vector<std::size_t> ContactWorld::cluster_sizes() const {
  std::vector<std::size_t> all(impl_->pieces.size()), sizes(impl_->pieces.size(), 0);
  std::iota(all.begin(), all.end(), 0);
  for (const auto& members : impl_->glued_components(all))
    for (std::size_t i : members) sizes[i] = members.size();
  return sizes;
}

bool ContactWorld::same_cluster(std::size_t a, std::size_t b) const {
  if (!impl_->built) impl_->build_bodies();
  const int body = impl_->pieces[a].body;
  return body >= 0 && body == impl_->pieces[b].body;
}

std::size_t ContactWorld::bonds_left() const {
  return static_cast<std::size_t>(
      std::count_if(impl_->bonds.begin(), impl_->bonds.end(), [](const Impl::Bond& b) { return b.intact; }));
}

double ContactWorld::deepest_penetration() const {
  const Impl& m = *impl_;
  // The piece a contact point is on: a body's own, or the compound child's.
  auto piece_of = [&](const btCollisionObject* object, int child) -> const Impl::Piece* {
    const int index = object->getUserIndex();
    if (index < 0) return nullptr;
    const Impl::Body& b = m.bodies[index];
    if (b.members.size() == 1) return &m.pieces[b.members[0]];
    return child >= 0 && static_cast<std::size_t>(child) < b.child_piece.size() ? &m.pieces[b.child_piece[child]]
                                                                               : nullptr;
  };
  double deepest = 0;
  btCollisionDispatcher& dispatcher = const_cast<ParallelDispatcher&>(m.dispatcher);
  for (int k = 0; k < dispatcher.getNumManifolds(); ++k) {
    const btPersistentManifold* manifold = dispatcher.getManifoldByIndexInternal(k);
    for (int c = 0; c < manifold->getNumContacts(); ++c) {
      const btManifoldPoint& point = manifold->getContactPoint(c);
      if (point.getDistance() >= 0) continue;
      const Impl::Piece* a = piece_of(manifold->getBody0(), point.m_index0);
      const Impl::Piece* b = piece_of(manifold->getBody1(), point.m_index1);
      if (!a || !b) continue;
      deepest = std::max(deepest, -point.getDistance() / std::min(a->size, b->size));
    }
  }
  return deepest;
}

}  // namespace shardkit::sim::detail
