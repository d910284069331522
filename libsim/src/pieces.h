// The parts of a PartsScene as rigid shapes for the `pieces` group.
#pragma once

#include <vector>

#include "rigid_body.h"
#include "shardkit/model.h"
#include "shardkit/result.h"

namespace shardkit::sim::detail {

// Mass and inertia come from the parts file (fracture's extras); the hull from the
// part's vertices. A part without mass (an open surface) gets the mass and inertia
// of a unit-density sphere of its bounding radius, so it can still move.
RigidShape rigid_shape(const Part& part);

// A point on the shape's surface (rest frame), area-weighted, from two uniform
// numbers and a third for the triangle.
Vec3 surface_point(const RigidShape& shape, double pick, double u, double v);

}  // namespace shardkit::sim::detail
