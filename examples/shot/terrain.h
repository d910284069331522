// The seed's terrain: a height field made by fault formation (the seed's chapter 4;
// the method as J. Shankel gives it in "Fractal Terrain Generation - Fault
// Formation", Game Programming Gems, 2000): many random lines through the board's
// centre, each lifting or lowering everything on one side of it by one amount.
#pragma once

#include <cstdint>
#include <vector>

#include "shardkit/model.h"
#include "shardkit/result.h"

namespace shardkit::shot {

struct TerrainSettings {
  int points = 65;            // a side: 65 x 65 height points, 64 x 64 squares
  double spacing = 0.96;      // between neighbouring points, in the x-z plane
  int faults = 800;           // lines drawn
  double fault_step = 0.08;   // each fault moves its side by U(-step, step)
  double min_height = -2, max_height = 2;
  std::uint64_t seed = 1;
};

// Heights, row-major: height[j * points + i] is the point at
// x = (i - (points - 1) / 2) * spacing, z = (j - (points - 1) / 2) * spacing.
struct HeightField {
  int points = 0;
  double spacing = 0;
  double min_height = 0, max_height = 0;
  std::vector<double> height;
  Vec3 position(int i, int j) const;
};

// Edge points never move. A fault that takes a point past a limit pushes it back
// inside by a random fraction (a half to all) of the fault's step, never onto the
// limit: clamping would leave flat patches. Input error for settings out of range.
[[nodiscard]] Result<HeightField> fault_line_terrain(const TerrainSettings& settings);

// The height field as static scenery: two triangles a square (counter-clockwise seen
// from above), smooth normals, and one texture over the whole board in which each
// square is one tile of a pattern, lighter the higher the ground there (from 35% at
// the board's lowest point to 100% at its highest: the seed's look). `texels` a square; the texture is (points - 1) * texels a side.
// `origin` is where the board's centre point goes (its heights are added to origin.y).
[[nodiscard]] Result<Scenery> terrain_scenery(const HeightField& field, int texels = 8, Vec3 origin = {});

}  // namespace shardkit::shot
