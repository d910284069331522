// Bounce domains drawn as meshes, so the output shows what the pieces collided with.
#pragma once

#include <string>

#include "domains.h"
#include "shardkit/model.h"

namespace shardkit::sim::detail {

// The domain's surface as a Scenery named `name` with one grey material (two-sided
// for the flat kinds). An infinite Plane becomes a square of side `extent` centred
// where `centre` projects onto it. Kinds that are no surface (Point, Line, Blob,
// Union, Pieces) give an empty mesh.
Scenery domain_scenery(const Domain& domain, const std::string& name, Vec3 centre, double extent);

}  // namespace shardkit::sim::detail
