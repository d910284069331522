// From the seed's level files to the pipeline's inputs (issue 13): the fleet of ships
// as one mesh, the Voronoi seeds that break each ship into pieces, and an ordinary
// `simulate` script that flies each ship along its velocity, hits it, and lets its
// pieces fall, smoke and land (examples/shot/README.md, "From a level to a shot").
//
// The seed's game scrolled the terrain toward a fixed camera. Here the terrain stays
// (a static collider, so landed pieces stay where they land) and the camera and the
// ships travel with the scroll instead: a level's positions and velocities are in the
// scrolling frame, the script's in the world, so a ship launched at time L from p
// with velocity v starts at p - (0, 0, scroll L) and flies at v - (0, 0, scroll).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "level_file.h"
#include "shardkit/model.h"
#include "shardkit/result.h"

namespace shardkit::shot {

struct ShotSettings {
  int first_level = 0;          // where the shot starts; `nextlevel` goes on to the next
  double time_unit = 0.01;      // seconds a level time unit (the delays)
  double scroll = 4;            // units a second the terrain passes under the camera
  double hit_after = 1.5;       // seconds from a ship's launch to its hit
  double settle = 2;          // seconds the shot runs on after the last hit
  double fps = 30;
  int substeps = 8;
  std::uint64_t seed = 1;       // the Voronoi seeds' and the script's
  std::string terrain = "terrain.glb";  // the scenery file the script names
  // Where the camera starts (the seed's view from behind and above the player); it
  // looks at the middle of the ships' hits as they are seen from it (in the scrolling
  // frame), and travels with the scroll.
  Vec3 eye{0, 5, 6};
  double fov = 45;
};

// One ship of the shot, in world units and seconds.
struct ShipPlan {
  EnemyType type = EnemyType::Fighter;
  int line = 0;           // its line in the level file
  Vec3 start;             // where it waits until its launch (its outline's centre)
  Vec3 velocity;          // from its launch to its hit
  double launch = 0, hit = 0;
  Vec3 half_extent;       // of its bounding box
  Vec3 hit_point;         // the blast's centre: in one wing's root, where it is hit
  int seeds = 0;          // Voronoi seeds in its box
};

struct ShotPlan {
  std::vector<ShipPlan> ships;
  Model fleet;                // every ship where it starts, as one mesh
  std::vector<Vec3> seeds;    // fracture --points: the ships' Voronoi seeds, ship by ship
  double duration = 0;
  std::string script;         // the simulate script
};

// Voronoi seeds a ship of this type gets (its pieces: 20 to 40).
[[nodiscard]] int seeds_for(EnemyType type);

// The shot of settings.first_level and the levels that follow it by `nextlevel`.
// `source` names the level file in the script's header comment. Input error when the
// level does not exist or holds no enemy.
[[nodiscard]] Result<ShotPlan> plan_shot(const std::vector<Level>& levels, const ShotSettings& settings,
                                         const std::string& source);

// The seeds as fracture's --points file reads them, one `x y z` a line.
[[nodiscard]] std::string seeds_text(const std::vector<Vec3>& seeds);

}  // namespace shardkit::shot
