#include "shardkit/sim/simulate.h"

#include <exception>

#include "parts_backend.h"
#include "shardkit/guard.h"
#include "simulation.h"

namespace shardkit::sim {
namespace {

using namespace detail;

int pieces_group(const Simulation& sim) {
  for (std::size_t i = 0; i < sim.group_count(); ++i)
    if (sim.group(i).pieces) return static_cast<int>(i);
  return -1;
}

Result<Track> run(const Script& script, const PartsScene* parts, const SimulateSettings& settings) {
  const PartsScene empty;
  PartsBackend backend(parts ? *parts : empty);
  SimulationOptions options;
  options.seed = settings.seed;
  options.threads = settings.threads;  // 0: every hardware thread
  options.pieces = parts ? &backend : nullptr;
  Result<Simulation> created = Simulation::create(script, options);
  if (!created) return created.error();
  Simulation& sim = *created;
  const int pieces = pieces_group(sim);

  Track track;
  track.fps = script.fps;
  track.frames = script.frames;
  for (int frame = 0; frame < script.frames; ++frame) {
    if (frame > 0)
      for (int s = 0; s < script.substeps; ++s) sim.step();
    if (parts) {
      if (pieces >= 0) backend.sync_from(sim.group(static_cast<std::size_t>(pieces)));
      backend.snapshot_into(track);
    }
    sim.snapshot_into(track);
    if (settings.on_progress) settings.on_progress(frame + 1, script.frames);
  }
  return track;
}

}  // namespace

Result<Track> simulate(const Script& script, const PartsScene* parts, const SimulateSettings& settings) {
  return guard(script.at.file, "simulating", [&] { return run(script, parts, settings); });
}

}  // namespace shardkit::sim
