// Bullet's narrow phase over the parallel layer. Debian's Bullet is built without
// BT_THREADSAFE (no task scheduler, allocators unlocked), so only work that allocates
// nothing runs in parallel: pairs of convex shapes (or a convex shape and a plane)
// whose collision algorithm and manifold already exist. Everything else, which may
// create or free algorithms and manifolds, runs first on the calling thread in the
// pair cache's order, as Bullet's own dispatcher would. Each pair writes only its own
// manifold, so the result has the same bits for any thread count.
#pragma once

#include <btBulletCollisionCommon.h>

#include <vector>

#include "shardkit/parallel.h"

namespace shardkit::sim::detail {

class ParallelDispatcher final : public btCollisionDispatcher {
 public:
  ParallelDispatcher(btCollisionConfiguration* configuration, unsigned threads)
      : btCollisionDispatcher(configuration), parallel_(threads) {}

  void dispatchAllCollisionPairs(btOverlappingPairCache* pairs, const btDispatcherInfo& info,
                                 btDispatcher* dispatcher) override;

 private:
  [[nodiscard]] bool settled(btBroadphasePair& pair);

  Parallel parallel_;
  std::vector<btBroadphasePair*> ready_;
  btManifoldArray manifolds_;  // scratch for settled()
};

}  // namespace shardkit::sim::detail
