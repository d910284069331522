// The shot's enemy ships (issue 13): one closed mesh a ship, made by the example so the
// demo needs no asset. A ship is its top-view outline (fuselage, wings and tail in one
// polygon) extruded to a slab, with a canopy: a raised dome over a scaled copy of the
// outline near the nose. Two materials, hull and canopy glass, and UVs from above.
#pragma once

#include <vector>

#include "level_file.h"
#include "shardkit/model.h"

namespace shardkit::shot {

// The outline seen from above, counter-clockwise around (0, 0) in the x-z plane (x
// right, z toward the nose's side, +z), star-shaped about (0, 0): every vertex sees the
// origin, so fans from it triangulate the slab's faces.
[[nodiscard]] std::vector<Vec2> ship_outline(EnemyType type);

// The slab's thickness (the canopy rises above it).
[[nodiscard]] double ship_thickness(EnemyType type);

// The ship nose toward +z, centred on the origin (the outline's star centre), closed,
// every triangle counter-clockwise from outside. Material 0 is the hull (its colour by
// type), 1 the canopy.
[[nodiscard]] Model ship_model(EnemyType type);

}  // namespace shardkit::shot
