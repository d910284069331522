// Actions compiled from ActionCalls: parameters read by name into their struct
// (action_params.h), range-checked, domains compiled, and the dt-dependent factors
// precomputed in float for the hot loops. The engine
// runs a step's consecutive per-particle actions fused over cache-sized chunks
// (run_particle_op), and the others, which need the whole group, alone
// (run_group_op). Formulas: particle-api.md's action table, defects fixed as listed.
#pragma once

#include <cstdint>
#include <vector>

#include "action_params.h"
#include "domains.h"
#include "particles.h"
#include "pieces_hook.h"
#include "shardkit/parallel.h"
#include "shardkit/result.h"
#include "shardkit/sim/script.h"

namespace shardkit::sim::detail {

struct SourceInit {  // SourceState with its domains compiled
  Domain velocity, rot_velocity, up;
  Vec3 color{1, 1, 1};
  double alpha = 1, size = 1, age = 0, mass = 1;
};

struct Op {
  ActionKind kind = ActionKind::Move;
  const ActionCall* call = nullptr;  // owned by the Simulation's copy of the script
  std::uint32_t index = 0;           // in its group, blocks' actions counted in order (random key)
  int block = -1;                    // TimedBlock index, -1 outside any
  bool per_particle = true;          // false: needs the whole group (a barrier for fusing)
  bool kills = false;                // marks dead particles
  bool backend = false;              // pieces group: Bounce/Sink/Move go to the PiecesBackend

  ActionParams params;  // the struct of `kind`, with its derived hot-loop factors

  // The parameters as kind's struct; kind and struct are matched by compile_op.
  template <class P>
  const P& get() const {
    return std::get<P>(params);
  }
};

// Errors are "FILE:LINE:COL: Action: message" at the call (located()).
[[nodiscard]] Result<Op> compile_op(const ActionCall& call, double dt, bool pieces_group, const PiecesBackend* backend);

// One op as it runs in this step: what changes from step to step.
struct OpRun {
  const Op* op = nullptr;
  StepContext ctx;
  ActionKey key;
  std::int64_t moves = 0;   // the group's move count when this op runs (KillOld's ages)
  double radius = 0;        // Explosion's blast front this step
  double time_left = 0;     // Restore's, counted down from its block's start
};

// Sets what depends on the time `since` its block started: Explosion's blast front
// (grown at its velocity, or its fixed radius) and Restore's time left.
void set_block_timing(OpRun& r, double since);

// Runs a per-particle op on particles [begin, end). Kill ops set dead[i].
void run_particle_op(const OpRun& r, ParticleGroup& g, std::size_t begin, std::size_t end, std::uint8_t* dead);

// Runs an op that needs the whole group. Kill-type backend ops fill dead (sized and
// zeroed by the caller) and the caller compacts.
void run_group_op(const OpRun& r, ParticleGroup& g, const SourceInit& source, PiecesBackend* backend,
                  const Parallel& parallel, std::vector<std::uint8_t>& dead);

}  // namespace shardkit::sim::detail
