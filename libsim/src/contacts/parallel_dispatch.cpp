#include "contacts/parallel_dispatch.h"

namespace shardkit::sim::detail {
namespace {

const btCollisionObject* object(const btBroadphaseProxy* proxy) {
  return static_cast<const btCollisionObject*>(proxy->m_clientObject);
}

bool convex_or_plane(const btCollisionShape* shape) {
  return shape->isConvex() || shape->getShapeType() == STATIC_PLANE_PROXYTYPE;
}

// What btCollisionDispatcher::defaultNearCallback does for a discrete step, once the
// pair has its algorithm.
void process(btBroadphasePair& pair, const btDispatcherInfo& info) {
  const btCollisionObject* a = object(pair.m_pProxy0);
  const btCollisionObject* b = object(pair.m_pProxy1);
  btCollisionObjectWrapper wrap_a(nullptr, a->getCollisionShape(), a, a->getWorldTransform(), -1, -1);
  btCollisionObjectWrapper wrap_b(nullptr, b->getCollisionShape(), b, b->getWorldTransform(), -1, -1);
  btManifoldResult result(&wrap_a, &wrap_b);
  pair.m_algorithm->processCollision(&wrap_a, &wrap_b, info, &result);
}

}  // namespace

// A pair whose processing allocates nothing: both shapes convex (or one a plane, whose
// algorithm makes its manifold when it is made), the algorithm there, and its manifold
// made (a convex pair's algorithm makes it on its first run).
bool ParallelDispatcher::settled(btBroadphasePair& pair) {
  const btCollisionObject* a = object(pair.m_pProxy0);
  const btCollisionObject* b = object(pair.m_pProxy1);
  if (!pair.m_algorithm || !convex_or_plane(a->getCollisionShape()) || !convex_or_plane(b->getCollisionShape()) ||
      (a->getCollisionShape()->getShapeType() == STATIC_PLANE_PROXYTYPE &&
       b->getCollisionShape()->getShapeType() == STATIC_PLANE_PROXYTYPE))
    return false;
  manifolds_.resize(0);
  pair.m_algorithm->getAllContactManifolds(manifolds_);
  return manifolds_.size() == 1;
}

void ParallelDispatcher::dispatchAllCollisionPairs(btOverlappingPairCache* pairs, const btDispatcherInfo& info,
                                                   btDispatcher* dispatcher) {
  if (parallel_.threads() == 1 || info.m_dispatchFunc != btDispatcherInfo::DISPATCH_DISCRETE)
    return btCollisionDispatcher::dispatchAllCollisionPairs(pairs, info, dispatcher);
  btBroadphasePairArray& all = pairs->getOverlappingPairArray();
  ready_.clear();
  for (int i = 0; i < all.size(); ++i) {
    btBroadphasePair& pair = all[i];
    if (!needsCollision(object(pair.m_pProxy0), object(pair.m_pProxy1))) continue;
    if (settled(pair)) ready_.push_back(&pair);
    else getNearCallback()(pair, *this, info);
  }
  parallel_.for_blocks(ready_.size(), 16, [&](std::size_t begin, std::size_t end) {
    for (std::size_t k = begin; k < end; ++k) process(*ready_[k], info);
  });
}

}  // namespace shardkit::sim::detail
