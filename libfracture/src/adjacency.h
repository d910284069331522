// Which parts touch across a crack, and over how much area: every cap triangle
// facing along its plane's normal is matched to the cap of another part facing the
// other way that holds its centroid. Areas are counted from the first side only and
// given to both, so the relation is symmetric to the bit.
#pragma once

#include <map>
#include <vector>

#include "shardkit/fracture/fracture.h"
#include "shardkit/parallel.h"
#include "work_mesh.h"

namespace shardkit::fracture::detail {

struct CapGroups {
  // Per part: the group (a plane all its caps of that material lie on) of material
  // cap_base + k. Parts whose caps share a group lie on one plane.
  std::vector<std::vector<std::uint32_t>> group_of_material;
  std::vector<Plane> group_planes;
};

// Per part: neighbour part -> shared area. Only parts with include[p] take part.
std::vector<std::map<std::uint32_t, double>> shared_cap_areas(const std::vector<WorkMesh>& parts, std::uint32_t cap_base,
                                                              const CapGroups& groups, const std::vector<char>& include,
                                                              const Parallel& parallel);

}  // namespace shardkit::fracture::detail
