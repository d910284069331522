// The particle engine: groups built from a Script's GroupSpecs, stepped with one dt
// (Script::time_step()). Each step runs every group's steps in script order; a
// TimedBlock's actions run in its place when it is active (`at T`: the first step
// whose start time is >= T; `during T0 T1`: steps with T0 <= t < T1, t the step's
// start time). Consecutive per-particle actions run fused over chunks of particles
// on the parallel layer (shardkit/parallel.h); Source, Vertex, Sort, Follow, the n-body actions and the
// pieces backend's actions run alone, in order. Results are the same bits for any
// thread count (randomness is keyed, see rng.h; work splits are fixed ranges).
//
// The pieces: see pieces_hook.h. A caller that simulates parts passes a
// PiecesBackend in SimulationOptions; create() hands it the `pieces` group to fill
// and routes that group's Bounce, Sink and Move to it.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>

#include "particles.h"
#include "pieces_hook.h"
#include "shardkit/result.h"
#include "shardkit/sim/script.h"
#include "shardkit/track.h"

namespace shardkit::sim::detail {

struct SimulationOptions {
  std::optional<std::uint64_t> seed;  // the command line's --seed; Script::seed when absent
  unsigned threads = 0;               // 0: every hardware thread
  PiecesBackend* pieces = nullptr;    // not owned; must outlive the Simulation
};

class Simulation {
 public:
  // Compiles the script's actions and domains and checks what the parser cannot:
  // domain kinds an action supports, geometry (zero normals, inner > outer radius),
  // a pieces group or Pieces domain without a backend. Errors are ErrorKind::Input.
  static Result<Simulation> create(const Script& script, SimulationOptions options);

  Simulation(Simulation&&) noexcept;
  Simulation& operator=(Simulation&&) noexcept;
  ~Simulation();

  void step();  // one dt

  double dt() const;
  double time() const;              // step_index() * dt(): no accumulated drift
  std::int64_t step_index() const;  // steps run so far
  std::uint64_t seed() const;

  ParticleGroup& group(std::size_t i);
  const ParticleGroup& group(std::size_t i) const;
  std::size_t group_count() const;

  // Appends the current state of every non-pieces group as one frame to the
  // ParticleTrack of the same name (created on first use).
  void snapshot_into(Track& track) const;

 private:
  struct State;
  explicit Simulation(std::unique_ptr<State> s);
  std::unique_ptr<State> s_;
};

}  // namespace shardkit::sim::detail
