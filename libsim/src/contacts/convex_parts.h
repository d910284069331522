// Convex parts for pieces that are far from convex, so that a U-shaped piece holds
// what falls into it instead of colliding as its hull.
#pragma once

#include "contacts/contact_world.h"
#include "shardkit/model.h"

namespace shardkit::sim::detail {

// A piece is far from convex when its hull's volume exceeds its own by more than this
// fraction; nearer convex than that, its hull is what it collides with.
constexpr double kConvexSlack = 0.15;

// The volume of the convex hull of `points`.
double hull_volume(const std::vector<Vec3>& points);

// Empty when the piece (its rest-frame mesh, closed, of `volume`) is near enough
// convex; otherwise the vertices of its convex parts (HACD, K. Mamou and F. Ghorbel,
// "A simple and efficient approach for 3D mesh approximate convex decomposition",
// ICIP 2009, as Bullet's extras ship it).
ConvexParts convex_parts(const Mesh& mesh, double volume, const std::vector<Vec3>& hull);

}  // namespace shardkit::sim::detail
