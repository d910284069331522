#include "contacts/contact_world.h"

#include <btBulletDynamicsCommon.h>

#include <vector>

namespace shardkit::sim::detail {
namespace {

btVector3 bt(Vec3 v) { return {v.x, v.y, v.z}; }
Vec3 ours(const btVector3& v) { return {v.x(), v.y(), v.z()}; }
btQuaternion bt(const Quat& q) { return {q.x, q.y, q.z, q.w}; }
Quat ours(const btQuaternion& q) { return {q.x(), q.y(), q.z(), q.w()}; }

btMatrix3x3 bt(const Mat3& m) { return {m[0], m[1], m[2], m[3], m[4], m[5], m[6], m[7], m[8]}; }

// A piece's principal frame: Bullet integrates bodies whose inertia is diagonal in
// their local axes, while ours is a full tensor about the centre of mass in the rest
// frame's (world) axes. Bullet's Jacobi diagonalisation gives the rotation R with
// inertia = R diag(I) R^T; the body's local frame is R.
struct Principal {
  btMatrix3x3 axes;     // columns: the principal axes in rest-frame coordinates
  btVector3 moments;    // the principal moments
};

Principal principal_frame(const Mat3& inertia) {
  btMatrix3x3 tensor = bt(inertia);
  btMatrix3x3 axes;
  axes.setIdentity();
  tensor.diagonalize(axes, 1e-12, 32);  // tensor becomes diag, axes the rotation
  return {axes, {tensor[0][0], tensor[1][1], tensor[2][2]}};
}

}  // namespace

struct ContactWorld::Impl {
  ContactSettings settings;
  btDefaultCollisionConfiguration configuration;
  btCollisionDispatcher dispatcher{&configuration};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &configuration};

  struct Piece {
    std::unique_ptr<btConvexHullShape> shape;
    std::unique_ptr<btRigidBody> body;
    btMatrix3x3 axes;  // principal axes (rest frame)
  };
  std::vector<Piece> pieces;
  std::vector<std::unique_ptr<btCollisionShape>> static_shapes;
  std::vector<std::unique_ptr<btCollisionObject>> statics;

  ~Impl() {
    for (Piece& p : pieces)
      if (p.body->isInWorld()) world.removeRigidBody(p.body.get());
    for (auto& s : statics) world.removeCollisionObject(s.get());
  }

  void add_static(std::unique_ptr<btCollisionShape> shape, const btTransform& where) {
    auto object = std::make_unique<btCollisionObject>();
    object->setCollisionShape(shape.get());
    object->setWorldTransform(where);
    object->setFriction(settings.friction);
    object->setRestitution(settings.restitution);
    world.addCollisionObject(object.get());
    static_shapes.push_back(std::move(shape));
    statics.push_back(std::move(object));
  }
};

ContactWorld::ContactWorld(const ContactSettings& settings) : impl_(std::make_unique<Impl>()) {
  impl_->settings = settings;
  impl_->world.setGravity(btVector3(0, 0, 0));
  btContactSolverInfo& solver = impl_->world.getSolverInfo();
  solver.m_numIterations = 20;
}

ContactWorld::~ContactWorld() = default;

std::size_t ContactWorld::add_piece(const RigidShape& shape, const RigidState& state) {
  Impl::Piece piece;
  const Principal frame = principal_frame(shape.inertia);
  piece.axes = frame.axes;
  piece.shape = std::make_unique<btConvexHullShape>();
  // Hull points in the principal frame: p' = R^T p.
  const btMatrix3x3 to_local = frame.axes.transpose();
  for (const Vec3& p : shape.hull) piece.shape->addPoint(to_local * bt(p), false);
  // Bullet pads a hull by its collision margin: 0.04 units by default, whatever the
  // piece's size, which would hold pieces that far apart. With polyhedral contacts
  // (below) two hulls touch face to face and the margin is left out; against the
  // static shapes it is not, so it is kept at 0.5% of the piece's radius, within the
  // issue's 1% bound. (Shrinking the hull by the margin first made hull-hull contacts
  // sink by twice the margin.)
  piece.shape->setMargin(0.005 * shape.radius);
  piece.shape->recalcLocalAabb();
  // Face-on contacts get a whole manifold (separating axes and clipping) instead of one
  // point a step from GJK/EPA: stacks stand instead of creeping.
  piece.shape->initializePolyhedralFeatures();
  btTransform where(bt(state.orientation) * [&] {
    btQuaternion q;
    frame.axes.getRotation(q);
    return q;
  }(), bt(state.position));
  btRigidBody::btRigidBodyConstructionInfo info(shape.mass, nullptr, piece.shape.get(), frame.moments);
  info.m_startWorldTransform = where;
  info.m_friction = impl_->settings.friction;
  info.m_restitution = impl_->settings.restitution;
  piece.body = std::make_unique<btRigidBody>(info);
  piece.body->setLinearVelocity(bt(state.velocity));
  piece.body->setAngularVelocity(bt(state.angular_velocity));
  if (!impl_->settings.sleeping) piece.body->setActivationState(DISABLE_DEACTIVATION);
  impl_->world.addRigidBody(piece.body.get());
  impl_->pieces.push_back(std::move(piece));
  return impl_->pieces.size() - 1;
}

void ContactWorld::add_plane(Vec3 point, Vec3 normal) {
  const btVector3 n = bt(normal).normalized();
  impl_->add_static(std::make_unique<btStaticPlaneShape>(n, n.dot(bt(point))), btTransform::getIdentity());
}

void ContactWorld::add_box(Vec3 lo, Vec3 hi) {
  const btVector3 half = (bt(hi) - bt(lo)) * 0.5;
  btTransform where = btTransform::getIdentity();
  where.setOrigin((bt(hi) + bt(lo)) * 0.5);
  impl_->add_static(std::make_unique<btBoxShape>(half), where);
}

void ContactWorld::set_velocities(std::size_t piece, Vec3 velocity, Vec3 angular_velocity) {
  btRigidBody& body = *impl_->pieces[piece].body;
  const btVector3 v = bt(velocity), w = bt(angular_velocity);
  // A sleeping piece the actions did not touch stays asleep; a changed one wakes.
  if (body.getLinearVelocity() != v || body.getAngularVelocity() != w) {
    body.setLinearVelocity(v);
    body.setAngularVelocity(w);
    if (v.length2() > 0 || w.length2() > 0) body.activate();
  }
}

void ContactWorld::step(double dt) { impl_->world.stepSimulation(dt, 0, dt); }

RigidState ContactWorld::state(std::size_t piece) const {
  const Impl::Piece& p = impl_->pieces[piece];
  const btTransform& where = p.body->getWorldTransform();
  btQuaternion principal;
  p.axes.getRotation(principal);
  RigidState s;
  s.position = ours(where.getOrigin());
  s.orientation = ours((where.getRotation() * principal.inverse()).normalized());
  s.velocity = ours(p.body->getLinearVelocity());
  s.angular_velocity = ours(p.body->getAngularVelocity());
  return s;
}

void ContactWorld::remove_piece(std::size_t piece) {
  Impl::Piece& p = impl_->pieces[piece];
  if (p.body->isInWorld()) impl_->world.removeRigidBody(p.body.get());
}

bool ContactWorld::asleep(std::size_t piece) const {
  return impl_->pieces[piece].body->getActivationState() == ISLAND_SLEEPING;
}

std::size_t ContactWorld::piece_count() const { return impl_->pieces.size(); }

}  // namespace shardkit::sim::detail
