// ContactWorld's insides, shared by its files: the pieces, the bodies they ride
// (contact_world.cpp), the static colliders (statics.cpp) and the bonds between
// glued pieces (glue.cpp). Bullet types stay in libsim/src/contacts.
#pragma once

#include <BulletCollision/CollisionDispatch/btInternalEdgeUtility.h>
#include <btBulletDynamicsCommon.h>

#include <functional>
#include <memory>
#include <utility>
#include <vector>

#include "contacts/contact_world.h"
#include "contacts/parallel_dispatch.h"

namespace shardkit::sim::detail {

inline btVector3 bt(Vec3 v) { return {v.x, v.y, v.z}; }
inline Vec3 ours(const btVector3& v) { return {v.x(), v.y(), v.z()}; }
inline btQuaternion bt(const Quat& q) { return {q.x, q.y, q.z, q.w}; }
inline Quat ours(const btQuaternion& q) { return {q.x(), q.y(), q.z(), q.w()}; }
inline btMatrix3x3 bt(const Mat3& m) { return {m[0], m[1], m[2], m[3], m[4], m[5], m[6], m[7], m[8]}; }

// A shape that keeps a contact point while its distance is under 2% of the shape's
// size (its angular motion disc), Bullet's relative rule, whatever the global factor:
// that factor also pads every broadphase box, and set_contact_distance sets it from
// the pieces' size rather than Bullet's fixed 0.02 units.
template <class Shape>
class RelativeBreaking final : public Shape {
 public:
  using Shape::Shape;
  btScalar getContactBreakingThreshold(btScalar) const override { return this->getAngularMotionDisc() * 0.02; }
};

// Bullet's world with a hook between the narrow phase and the islands: the one place
// in a step where the contacts are known and the solver has not yet run.
class RestingWorld final : public btDiscreteDynamicsWorld {
 public:
  using btDiscreteDynamicsWorld::btDiscreteDynamicsWorld;
  std::function<void()> before_islands;

 protected:
  void calculateSimulationIslands() override {
    if (before_islands) before_islands();
    btDiscreteDynamicsWorld::calculateSimulationIslands();
  }
};

struct ContactWorld::Impl {
  explicit Impl(const ContactSettings& s) : settings(s), dispatcher(&configuration, s.threads) {
    world.before_islands = [this] { rest_in_parts(); };
  }

  ContactSettings settings;
  btDefaultCollisionConfiguration configuration;
  ParallelDispatcher dispatcher;
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  RestingWorld world{&dispatcher, &broadphase, &solver, &configuration};

  struct Piece {
    double mass = 1;
    btMatrix3x3 inertia = btMatrix3x3::getIdentity();  // about the centre of mass, rest-frame axes
    double radius = 0, size = 0, inscribed = 0;
    // Collision shapes in the rest frame, one per convex part; `single` is what the
    // piece collides with on a body of its own, in its principal frame (a hull, or a
    // compound of the parts).
    std::vector<std::unique_ptr<btConvexHullShape>> parts;
    std::unique_ptr<btCollisionShape> single;
    std::unique_ptr<btCompoundShape> single_compound;  // owns nothing, points at parts
    btQuaternion principal = btQuaternion::getIdentity();  // rest frame -> principal frame
    btVector3 moments{1, 1, 1};                             // principal moments of inertia
    int body = -1;           // the body it rides, -1 before the first step or once removed
    btTransform local = btTransform::getIdentity();  // the piece's rest frame in its body's frame
    RigidState start;        // before the first step
    // Velocities as last reported (after a step) and as the actions left them.
    btVector3 reported_v{0, 0, 0}, reported_w{0, 0, 0}, action_v{0, 0, 0}, action_w{0, 0, 0};
    bool alive = true;
  };
  struct Body {
    std::unique_ptr<btRigidBody> rigid;
    std::unique_ptr<btCompoundShape> compound;  // a cluster's; children point at its pieces' parts
    std::vector<std::size_t> members;           // pieces, ascending
    std::vector<std::size_t> child_piece;       // compound child -> piece
    btVector3 last_action_dv{0, 0, 0};          // what the actions changed last step
    // At rest on its own (resting.cpp): held still as a static body, its mass and
    // principal moments kept here until it wakes.
    bool resting = false;
    bool moving = true;  // above its sleeping thresholds at the end of the last step
    btScalar rest_mass = 0;
    btVector3 rest_moments{0, 0, 0};
  };
  struct Bond {
    std::size_t a = 0, b = 0;
    double area = 0;
    bool intact = true;
  };
  std::vector<Piece> pieces;
  std::vector<Body> bodies;  // slots; a split cluster's slot is emptied (rigid null)
  std::vector<Bond> bonds;
  std::vector<std::vector<std::size_t>> piece_bonds;  // piece -> bond indices
  bool built = false;
  std::vector<std::unique_ptr<btCollisionShape>> static_shapes;
  std::vector<std::unique_ptr<btCollisionObject>> statics;
  std::vector<std::unique_ptr<btTriangleIndexVertexArray>> static_meshes;
  std::vector<std::vector<btScalar>> static_vertices;
  std::vector<std::vector<int>> static_indices;
  std::vector<std::unique_ptr<btTriangleInfoMap>> edge_maps;  // scenery's edges, for smooth_internal_edges

  ~Impl();
  void add_static(std::unique_ptr<btCollisionShape> shape, const btTransform& where, Surface surface);

  // Bodies for every piece, clusters along intact bonds (before the first step).
  void build_bodies();
  // The broadphase padding from the pieces' size (RelativeBreaking).
  void set_contact_distance();
  // The living pieces of `members` (ascending) grouped by the intact bonds between
  // them, in the order of each group's lowest piece.
  [[nodiscard]] std::vector<std::vector<std::size_t>> glued_components(const std::vector<std::size_t>& members) const;
  // A body for `members` (ascending, alive) from their current world states.
  void make_body(const std::vector<std::size_t>& members, const std::vector<RigidState>& states);
  void drop_body(int body);
  // Sleeping in parts (resting.cpp), before each step's islands: a body that has been
  // still for kRestAfter seconds and touches nothing that moves rests, however large
  // its island; a resting body that something moving touches wakes.
  void rest_in_parts();
  void rest(Body& body);
  // A sleeping body (resting, or asleep with its island) back to moving.
  void wake(Body& body);
  // Wakes every sleeping body touching `body` (before it leaves the world).
  void wake_neighbours(int body);
  // After a step: which bodies ended it moving (what wakes a resting body they touch).
  void note_motion();
  std::vector<std::pair<int, int>> touching;  // scratch: bodies in contact
  [[nodiscard]] RigidState piece_state(std::size_t piece) const;
  // The actions' velocities into each body that they changed.
  void push_velocities();
  // After a step: bonds over their strength break and their clusters split (glue.cpp).
  void break_bonds(double dt);
  // The cluster `body` split into the pieces' components along intact bonds, each
  // piece starting with the given velocities.
  void split(int body, const std::vector<RigidState>& states);
};

}  // namespace shardkit::sim::detail
