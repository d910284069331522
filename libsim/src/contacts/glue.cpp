// Glue that breaks. Glued pieces ride one rigid body (a cluster), so nothing inside it
// is ever solved for; what a bond carries is read off afterwards. A piece that took an
// impulse J in a step (its contacts' and the actions' together) but moved as the
// cluster did, by dv, was held by its bonds with J_held = m dv - J. That is shared
// among its bonds by area; a bond takes the part that pulls the piece towards its
// neighbour or slides it along the crack, and breaks when that exceeds strength * area
// * dt. The push towards the neighbour the piece is driven most squarely against is
// compression (a piece under the ones above it is held up by them so), borne by the
// bonds it presses on, each by its area and how squarely it meets the push; a bond
// breaks when its share exceeds crush strength * area * dt, so a dropped cluster
// cracks where it lands, where the ground's impulse comes in. Pieces whose
// bonds broke leave with the velocity they would have had on their own (v - J_held/m),
// at most twice as fast as they or the cluster were going. In the spirit of the stress
// estimates of NVIDIA Blast and Bullet's fracture demo, much simplified.
#include <algorithm>

#include "contacts/world_impl.h"

namespace shardkit::sim::detail {
namespace {

// The impulse every contact of the step put on each piece in a cluster, by the
// compound child it touched (bodies carry their index as Bullet's user index).
std::vector<btVector3> cluster_impulses(btCollisionDispatcher& dispatcher,
                                        const std::vector<ContactWorld::Impl::Body>& bodies, std::size_t pieces) {
  std::vector<btVector3> impulse(pieces, btVector3(0, 0, 0));
  auto add = [&](const btCollisionObject* object, int child, const btVector3& j) {
    const int index = object->getUserIndex();
    if (index < 0) return;
    const auto& body = bodies[index];
    if (body.members.size() < 2 || child < 0 || static_cast<std::size_t>(child) >= body.child_piece.size()) return;
    impulse[body.child_piece[child]] += j;
  };
  for (int k = 0; k < dispatcher.getNumManifolds(); ++k) {
    const btPersistentManifold* manifold = dispatcher.getManifoldByIndexInternal(k);
    for (int c = 0; c < manifold->getNumContacts(); ++c) {
      const btManifoldPoint& p = manifold->getContactPoint(c);
      // The normal points from body 1 to body 0; the solver's impulses push body 0
      // along it and along the friction directions, body 1 the other way.
      const btVector3 j = p.m_normalWorldOnB * p.m_appliedImpulse +
                          p.m_lateralFrictionDir1 * p.m_appliedImpulseLateral1 +
                          p.m_lateralFrictionDir2 * p.m_appliedImpulseLateral2;
      add(manifold->getBody0(), p.m_index0, j);
      add(manifold->getBody1(), p.m_index1, -j);
    }
  }
  return impulse;
}

}  // namespace

// A light piece struck by a heavier body leaves at most at twice that body's speed
// plus its own (a ball off a bat): the most a released piece may speed up.
constexpr double kMostSpeedUp = 2;

void ContactWorld::Impl::break_bonds(double dt) {
  const double strength = settings.glue_strength;
  const double crush = settings.crush_strength >= 0 ? settings.crush_strength : 10 * strength;
  const std::size_t body_count = bodies.size();  // splitting appends
  const std::vector<btVector3> impulse = cluster_impulses(dispatcher, bodies, pieces.size());
  for (std::size_t index = 0; index < body_count; ++index) {
    Body& body = bodies[index];
    if (!body.rigid || body.members.size() < 2 || !body.rigid->isActive()) continue;
    std::vector<RigidState> states(pieces.size());
    for (std::size_t i : body.members) states[i] = piece_state(i);
    auto direction = [&](std::size_t from, std::size_t to) {
      return (bt(states[to].position) - bt(states[from].position)).normalized();
    };
    std::vector<btVector3> held(pieces.size(), btVector3(0, 0, 0));
    bool broke = false;
    for (std::size_t i : body.members) {
      Piece& p = pieces[i];
      auto towards = [&](const Bond& bond) { return direction(i, bond.a == i ? bond.b : bond.a); };
      const btVector3 total = impulse[i] + (p.action_v - p.reported_v) * p.mass;
      held[i] = (bt(states[i].velocity) - p.reported_v) * p.mass - total;
      // The neighbour the held impulse pushes the piece most squarely towards: that
      // push is compression; what is left is tension and shear.
      double glued_area = 0, pressed_weight = 0;
      btVector3 against(0, 0, 0);
      double most = 0;
      for (std::size_t b : piece_bonds[i]) {
        Bond& bond = bonds[b];
        if (!bond.intact) continue;
        glued_area += bond.area;
        const double along = held[i].dot(towards(bond));
        if (along < most) most = along, against = towards(bond);
        if (along < 0) pressed_weight -= along * bond.area;
      }
      if (glued_area <= 0) continue;
      for (std::size_t b : piece_bonds[i]) {
        Bond& bond = bonds[b];
        if (!bond.intact) continue;
        const double along = held[i].dot(towards(bond));
        if (along >= 0) continue;
        const double share = -most * (-along * bond.area / pressed_weight);
        if (share > crush * bond.area * dt) bond.intact = false, broke = true;
      }
      const btVector3 glue_load = held[i] - against * most;
      for (std::size_t b : piece_bonds[i]) {
        Bond& bond = bonds[b];
        if (!bond.intact) continue;
        const btVector3 to = towards(bond);
        const btVector3 share = glue_load * (bond.area / glued_area);
        const double pull = share.dot(to);
        const double load = std::max(pull, 0.0) + (share - to * pull).length();
        if (load > strength * bond.area * dt) bond.intact = false, broke = true;
      }
    }
    if (!broke) continue;
    // Each piece leaves with the velocity it would have had on its own, v - J_held / m
    // (the actions' velocity and its own contacts' impulse over its mass), but never
    // more than twice as fast as it came into the step or as the cluster moves where
    // it is: the contacts' impulse was the solver's for the whole cluster, and a sliver
    // that a cluster thousands of times its mass landed through left at thousands of
    // times the landing speed (10^6 units a second, seen in the shot).
    for (std::size_t i : body.members) {
      const btVector3 after = bt(states[i].velocity), alone = after - held[i] / pieces[i].mass;
      const double fastest = kMostSpeedUp * std::max(pieces[i].action_v.length(), after.length());
      states[i].velocity = ours(alone.length() <= fastest ? alone : alone * (fastest / alone.length()));
    }
    split(static_cast<int>(index), states);
  }
}

void ContactWorld::Impl::split(int index, const std::vector<RigidState>& states) {
  const std::vector<std::size_t> members = bodies[index].members;
  drop_body(index);
  for (std::size_t i : members)
    if (!pieces[i].alive) pieces[i].body = -1;
  for (const auto& component : glued_components(members)) make_body(component, states);
}

}  // namespace shardkit::sim::detail
