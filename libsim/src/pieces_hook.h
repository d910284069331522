// The hook through which the rigid pieces (the parts of PARTS.glb) plug into the
// particle engine. The engine knows nothing about meshes; a PiecesBackend does.
//
// How it works:
//  - The `pieces` group is an ordinary ParticleGroup whose particles are the parts.
//    Simulation::create() calls init_group() once: the backend appends one particle
//    per part (ids come out as 0..n-1 in append order, so id = part index), sets
//    pos = centre of mass, vel, rvel = angular velocity, mass, and may add `extra`
//    arrays (orientation quaternion, inertia...), which the engine keeps in step
//    through compaction. Or it keeps its per-part state indexed by id.
//  - Every other action of the pieces group (Gravity, Damping, RotDamping, Jet,
//    KillOld, ...) runs on those arrays as on any group. Bounce, Sink and Move are
//    not run as point actions: the engine calls bounce(), sink() and move() instead,
//    in the action's place in the list, on one thread, with the action's named
//    parameters (action_params.h; domains compiled). The engine counts the Move for
//    the pieces' ages itself; move() only moves.
//  - The Pieces(min_speed) domain (emit on piece surfaces, e.g. smoke) is answered by
//    surface_*(). Other groups' actions call these, possibly from two threads at
//    once, while the pieces group is not being changed: they must only read.
// A script that uses the pieces group or a Pieces domain without a backend is an
// input error from Simulation::create().
#pragma once

#include <cstdint>
#include <vector>

#include "rng.h"
#include "shardkit/sim/script.h"
#include "shardkit/result.h"
#include "shardkit/vec.h"

namespace shardkit::sim::detail {

class ParticleGroup;
struct BounceParams;
struct SinkParams;
struct MoveParams;

// Where in the simulation an action is running.
struct StepContext {
  std::uint64_t seed = 0;
  std::int64_t step = 0;     // steps run before this one
  double dt = 1;             // the one time step (Script::time_step())
  double time = 0;           // simulated time at the start of this step = step * dt
  double block_start = 0;    // start of the TimedBlock the action is in; 0 outside one
  std::uint32_t group = 0;   // the group's index in the script
  std::uint32_t action = 0;  // the action's index in its group (blocks' actions counted in order)

  ActionKey key() const { return ActionKey::make(seed, group, step, action); }
};

// Which pieces a Pieces domain means: those faster than min_speed; with intact false,
// not those still glued into the whole cluster they started in (an unbroken ship
// flying past), only free pieces and those of a cluster something broke off.
struct PiecesFilter {
  double min_speed = 0;
  bool intact = true;
};

class PiecesBackend {
 public:
  virtual ~PiecesBackend() = default;

  virtual Status init_group(ParticleGroup& pieces) = 0;
  // Called by create() for each Bounce of the pieces group: reject what the rigid
  // version does not support (e.g. a domain other than Plane). The message names
  // neither the action nor its place; the engine adds both.
  virtual Status check_bounce(const BounceParams& p) const = 0;

  virtual void bounce(ParticleGroup& pieces, const BounceParams& p, const StepContext& ctx) = 0;
  // Sets dead[i] = 1 for the pieces to remove (dead has pieces.size() zeros).
  virtual void sink(ParticleGroup& pieces, const SinkParams& p, const StepContext& ctx,
                    std::vector<std::uint8_t>& dead) = 0;
  virtual void move(ParticleGroup& pieces, const MoveParams& p, const StepContext& ctx) = 0;

  // The Pieces(min_speed, intact) domain. size: its weight in a Union (e.g. the
  // surface area of the pieces that qualify). generate: false when no piece qualifies
  // (a Source then emits nothing for that draw).
  virtual double surface_size(const PiecesFilter& which) const = 0;
  virtual bool surface_generate(const PiecesFilter& which, Draws& draws, Vec3& out) const = 0;
  virtual bool surface_contains(const PiecesFilter& which, Vec3 p) const = 0;
};

}  // namespace shardkit::sim::detail
