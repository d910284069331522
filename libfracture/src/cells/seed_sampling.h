// Seeds for Voronoi cells: uniform in the solid's volume, or clustered around an
// impact point (as Chaos's radial and Blast's clustered fracture), from a
// counter-based generator so the seeds depend on (seed, index) only.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "shardkit/vec.h"
#include "../work_mesh.h"

namespace shardkit::fracture::detail {

struct ImpactCluster {
  Vec3 centre;
  double radius = 0;
};

struct SeedSample {
  std::vector<Vec3> seeds;
  std::string error;  // non-empty: the volume (or the impact sphere's part of it) was not found
};

// solids: closed and outward (then "inside" is a point-in-solid test, and each seed
// picks a solid by volume first, so a sparse scene of small solids is sampled as
// well as one big one); open ones are sampled in their bounding box. A share of the
// seeds (kImpactShare) falls in the impact sphere, the rest anywhere in the volume.
SeedSample sample_seeds(const std::vector<WorkMesh>& solids, bool closed, std::size_t count, std::uint64_t seed,
                        const std::optional<ImpactCluster>& impact);

}  // namespace shardkit::fracture::detail
