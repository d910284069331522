// Sleeping in parts.
//
// Bullet puts bodies to sleep island by island (an island: the bodies its broadphase
// pairs link), and an island only once every body in it has been still for two
// seconds. A pile of a thousand pieces is one island with some piece on its flank
// always sliding or tumbling, so it never sleeps and every piece in it is tested and
// solved every step to the end (docs/performance.md, issue 11). Here a body that has
// been still for kRestAfter seconds, and whose contacts are all with static colliders,
// sleeping bodies or bodies as still as itself, rests on its own however large its
// island: it is made static (mass 0) until it wakes, so it joins no island, what lands
// on it meets a fixed body, and the narrow phase skips its pairs with other sleepers.
// It wakes when a body that was moving at the end of the last step touches it, when
// the actions change its velocity (push_velocities), or when a body it touches leaves
// the world (wake_neighbours). Bullet's own island sleeping goes on beside this.
#include <cmath>

#include "contacts/world_impl.h"

namespace shardkit::sim::detail {
namespace {

// Still this long (Bullet's deactivation clock: below both sleeping thresholds) before
// a body may rest alone. Shorter than Bullet's two seconds for an island: a resting
// body still wakes at a touch, so holding it sooner costs no stacking.
constexpr double kRestAfter = 0.5;

// The body a contact's object is, by Bullet's user index (make_body sets it); -1 for a
// static collider's object, which carries none.
int body_of(const btCollisionObject* object) { return object->getUserIndex(); }

}  // namespace

void ContactWorld::Impl::rest_in_parts() {
  if (!settings.sleeping) return;
  // Each manifold with points between two pieces' bodies, by body index.
  auto sleeping = [&](int b) { return bodies[b].rigid->getActivationState() == ISLAND_SLEEPING; };
  auto still = [&](int b) { return sleeping(b) || bodies[b].rigid->getDeactivationTime() >= kRestAfter; };
  touching.clear();
  for (int i = 0, n = dispatcher.getNumManifolds(); i < n; ++i) {
    const btPersistentManifold* m = dispatcher.getManifoldByIndexInternal(i);
    if (m->getNumContacts() == 0) continue;
    const int a = body_of(m->getBody0()), b = body_of(m->getBody1());
    if (a >= 0 && b >= 0) touching.emplace_back(a, b);
  }
  // Wake: a resting body touched by an awake one that was moving.
  std::vector<char> woken(bodies.size(), 0), unsettled(bodies.size(), 0);
  for (const auto& [a, b] : touching) {
    if (bodies[a].resting && !sleeping(b) && bodies[b].moving) woken[a] = 1;
    if (bodies[b].resting && !sleeping(a) && bodies[a].moving) woken[b] = 1;
  }
  for (std::size_t b = 0; b < bodies.size(); ++b)
    if (woken[b]) wake(bodies[b]);
  // Rest: still, and touching nothing that is not.
  for (const auto& [a, b] : touching) {
    if (!still(b)) unsettled[a] = 1;
    if (!still(a)) unsettled[b] = 1;
  }
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    Body& body = bodies[b];
    if (!body.rigid || unsettled[b] || body.resting) continue;
    const int state = body.rigid->getActivationState();
    if (state == ISLAND_SLEEPING || state == DISABLE_DEACTIVATION) continue;
    if (body.rigid->getDeactivationTime() >= kRestAfter) rest(body);
  }
}

void ContactWorld::Impl::rest(Body& body) {
  btRigidBody& rigid = *body.rigid;
  body.resting = true;
  body.rest_mass = 1 / rigid.getInvMass();
  const btVector3 inverse = rigid.getInvInertiaDiagLocal();
  body.rest_moments = {1 / inverse.x(), 1 / inverse.y(), 1 / inverse.z()};
  rigid.setLinearVelocity(btVector3(0, 0, 0));
  rigid.setAngularVelocity(btVector3(0, 0, 0));
  rigid.setMassProps(0, btVector3(0, 0, 0));  // static: no island, no motion
  rigid.updateInertiaTensor();
  rigid.setActivationState(ISLAND_SLEEPING);
}

void ContactWorld::Impl::wake(Body& body) {
  btRigidBody& rigid = *body.rigid;
  if (body.resting) {
    body.resting = false;
    rigid.setMassProps(body.rest_mass, body.rest_moments);
    rigid.updateInertiaTensor();
  }
  body.moving = true;
  rigid.activate(true);
}

void ContactWorld::Impl::wake_neighbours(int index) {
  const btCollisionObject* gone = bodies[index].rigid.get();
  for (int i = 0, n = dispatcher.getNumManifolds(); i < n; ++i) {
    const btPersistentManifold* m = dispatcher.getManifoldByIndexInternal(i);
    if (m->getNumContacts() == 0 || (m->getBody0() != gone && m->getBody1() != gone)) continue;
    const int b = body_of(m->getBody0() == gone ? m->getBody1() : m->getBody0());
    if (b >= 0 && bodies[b].rigid->getActivationState() == ISLAND_SLEEPING) wake(bodies[b]);
  }
}

void ContactWorld::Impl::note_motion() {
  for (Body& body : bodies) {
    if (!body.rigid) continue;
    const btRigidBody& rigid = *body.rigid;
    const double v = rigid.getLinearSleepingThreshold(), w = rigid.getAngularSleepingThreshold();
    body.moving = rigid.getLinearVelocity().length2() > v * v || rigid.getAngularVelocity().length2() > w * w;
  }
}

}  // namespace shardkit::sim::detail
