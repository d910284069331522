// The planes of a slice grid: counts[a] - 1 evenly spaced cuts across the box on
// each axis a, each tilted by up to jitter_degrees in a random direction and shifted
// by up to jitter_offset of the spacing, from a counter-based generator.
#pragma once

#include <cstdint>
#include <vector>

#include "shardkit/fracture/fracture.h"

namespace shardkit::fracture::detail {

std::vector<Plane> slice_planes(const SliceGrid& grid, const Vec3& box_min, const Vec3& box_max, std::uint64_t seed);

}  // namespace shardkit::fracture::detail
