// Runs a script: particle groups and, when parts are given, the `pieces` group's rigid
// bodies, sampled at every output frame.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "shardkit/model.h"
#include "shardkit/result.h"
#include "shardkit/sim/script.h"
#include "shardkit/track.h"

namespace shardkit::sim {

struct SimulateSettings {
  std::optional<std::uint64_t> seed;  // overrides the script's `seed`
  unsigned threads = 0;               // 0: every hardware thread; the result is the same for any value
  std::function<void(int, int)> on_progress;  // (frames done, frames), for a progress bar
};

// parts may be null (particles only); a script with a `pieces` group then fails.
// Frame 0 is the initial state; frame i is after i * substeps steps.
Result<Track> simulate(const Script& script, const PartsScene* parts, const SimulateSettings& settings);

// The track and the static colliders the pieces met, as meshes for the output to show:
// each Bounce domain of the pieces group, in the order they first acted (an infinite
// Plane as a square 20 times the scene's size). parts->scenery (what `scenery` lines
// loaded) is collided with too but not repeated here.
struct Simulated {
  Track track;
  std::vector<Scenery> colliders;
};
Result<Simulated> simulate_scene(const Script& script, const PartsScene* parts, const SimulateSettings& settings);

}  // namespace shardkit::sim
