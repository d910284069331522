#include "simulation.h"

#include <algorithm>

#include "actions.h"
#include "check_ranges.h"
#include "shardkit/parallel.h"

namespace shardkit::sim::detail {
namespace {

// Particles per fused chunk: the chunk's position and velocity (24 bytes a
// particle) stay in L1/L2 while every action of the run passes over it.
constexpr std::size_t kChunk = 2048;

struct BlockState {
  double start = 0, end = 0;
  bool once = false, fired = false;
};

struct GroupProgram {
  std::vector<Op> ops;
  std::vector<BlockState> blocks;
  SourceInit source;
};

Result<Domain> compile_state_domain(const DomainSpec& spec, Vec3 fallback, const PiecesBackend* backend) {
  if (spec.kind == DomainKind::Point && spec.args.empty()) {  // left unset: the API's default
    DomainSpec d;
    d.args = {fallback};
    return Domain::compile(d, backend);
  }
  return Domain::compile(spec, backend);
}

// The `source` settings' ranges, as the parser checks them (for Scripts built without it).
Status check_source_settings(const SourceState& s, const SourceLocation& group_at) {
  const std::pair<const char*, double> settings[] = {{"alpha", s.alpha}, {"size", s.size}, {"mass", s.mass}};
  for (const auto& [name, value] : settings)
    if (std::optional<std::string> e = source_setting_range_error(name, value))
      return input_error(located(group_at, "source: " + *e));
  return {};
}

Status compile_source(const SourceState& s, const PiecesBackend* backend, SourceInit& out) {
  Result<Domain> v = compile_state_domain(s.velocity, {0, 0, 0}, backend);
  if (!v) return v.error();
  Result<Domain> rv = compile_state_domain(s.rot_velocity, {0, 0, 0}, backend);
  if (!rv) return rv.error();
  Result<Domain> up = compile_state_domain(s.up, {0, 1, 0}, backend);
  if (!up) return up.error();
  out.velocity = std::move(v.value());
  out.rot_velocity = std::move(rv.value());
  out.up = std::move(up.value());
  out.color = s.color;
  out.alpha = s.alpha;
  out.size = s.size;
  out.age = s.age;
  out.mass = s.mass;
  return {};
}

Status compile_program(const GroupSpec& spec, double dt, const PiecesBackend* backend, GroupProgram& out) {
  if (Status s = check_source_settings(spec.source, spec.at); !s) return s;
  if (Status s = compile_source(spec.source, backend, out.source); !s) return s;
  std::uint32_t index = 0;
  auto add = [&](const ActionCall& call, int block) -> Status {
    Result<Op> op = compile_op(call, dt, spec.pieces, backend);
    if (!op) return op.error();
    op->index = index++;
    op->block = block;
    out.ops.push_back(std::move(op.value()));
    return {};
  };
  for (const Step& st : spec.steps) {
    if (const ActionCall* call = std::get_if<ActionCall>(&st)) {
      if (Status a = add(*call, -1); !a) return a;
      continue;
    }
    const TimedBlock& tb = std::get<TimedBlock>(st);
    int b = static_cast<int>(out.blocks.size());
    out.blocks.push_back({tb.start, tb.end, tb.once, false});
    for (const ActionCall& call : tb.actions)
      if (Status a = add(call, b); !a) return a;
  }
  return {};
}

// Times are k * dt; the slack keeps "t >= T" true on the step meant for T.
bool reached(double t, double T, double dt) { return t >= T - 1e-9 * dt; }

bool active(const BlockState& b, double t, double dt) {
  if (b.once) return !b.fired && reached(t, b.start, dt);
  return reached(t, b.start, dt) && !reached(t, b.end, dt);
}

}  // namespace

struct Simulation::State {
  Script script;  // the ops point into it
  std::uint64_t seed = 0;
  double dt = 1;
  std::int64_t step = 0;
  PiecesBackend* backend = nullptr;
  std::vector<ParticleGroup> groups;
  std::vector<GroupProgram> programs;
  std::unique_ptr<Parallel> parallel;  // made once: the threads outlive the steps
  std::vector<std::uint8_t> dead;  // scratch for kills
  std::vector<OpRun> runs;         // scratch: this step's active ops of one group

  void step_group(std::size_t gi);
  void run_fused(ParticleGroup& g, std::size_t first, std::size_t last);
};

Simulation::Simulation(std::unique_ptr<State> s) : s_(std::move(s)) {}
Simulation::Simulation(Simulation&&) noexcept = default;
Simulation& Simulation::operator=(Simulation&&) noexcept = default;
Simulation::~Simulation() = default;

Result<Simulation> Simulation::create(const Script& script, SimulationOptions options) {
  auto s = std::make_unique<State>();
  s->script = script;
  s->seed = options.seed.value_or(script.seed);
  s->dt = script.time_step();
  s->backend = options.pieces;
  if (!(s->dt > 0)) return input_error(located(script.at, "the time step must be positive (fps and substeps)"));
  const Script& own = s->script;
  s->programs.resize(own.groups.size());
  for (std::size_t gi = 0; gi < own.groups.size(); ++gi) {
    const GroupSpec& spec = own.groups[gi];
    if (spec.pieces && s->backend == nullptr)
      return input_error(located(spec.at, "group '" + spec.name + "' needs the parts' pieces"));
    Status st = compile_program(spec, s->dt, s->backend, s->programs[gi]);
    if (!st) return st.error();
    ParticleGroup g;
    g.name = spec.name;
    g.index = static_cast<std::uint32_t>(gi);
    g.pieces = spec.pieces;
    g.capacity = spec.capacity;
    g.dt = s->dt;
    s->groups.push_back(std::move(g));
  }
  for (ParticleGroup& g : s->groups)
    if (g.pieces) {
      Status st = s->backend->init_group(g);
      if (!st) return st.error();
    }
  s->parallel = std::make_unique<Parallel>(options.threads);
  return Simulation(std::move(s));
}

void Simulation::State::run_fused(ParticleGroup& g, std::size_t first, std::size_t last) {
  bool kills = false;
  for (std::size_t k = first; k < last; ++k) kills |= runs[k].op->kills;
  std::size_t n = g.size();
  if (kills) dead.assign(n, 0);
  // Chunks are fixed by the particle count; each writes only its own particles.
  parallel->for_blocks(n, kChunk, [&](std::size_t b, std::size_t e) {
    for (std::size_t k = first; k < last; ++k) run_particle_op(runs[k], g, b, e, dead.data());
  });
  if (kills) g.compact(dead);
}

void Simulation::State::step_group(std::size_t gi) {
  ParticleGroup& g = groups[gi];
  GroupProgram& prog = programs[gi];
  const double t = static_cast<double>(step) * dt;
  runs.clear();
  for (const Op& op : prog.ops) {
    if (op.block >= 0 && !active(prog.blocks[op.block], t, dt)) continue;
    OpRun r;
    r.op = &op;
    r.ctx = {seed, step, dt, t, op.block >= 0 ? prog.blocks[op.block].start : 0.0, g.index, op.index};
    r.key = r.ctx.key();
    set_block_timing(r, t - r.ctx.block_start);
    runs.push_back(r);
  }
  for (std::size_t k = 0; k < runs.size();) {
    if (!runs[k].op->per_particle) {
      OpRun& r = runs[k];
      r.moves = g.moves;
      bool kills = r.op->backend && r.op->kind == ActionKind::Sink;
      if (kills) dead.assign(g.size(), 0);
      run_group_op(r, g, prog.source, backend, *parallel, dead);
      if (kills) g.compact(dead);
      if (r.op->kind == ActionKind::Move) ++g.moves;
      ++k;
      continue;
    }
    std::size_t end = k;
    std::int64_t m = g.moves;
    for (; end < runs.size() && runs[end].op->per_particle; ++end) {
      runs[end].moves = m;  // the age KillOld sees includes the Moves before it
      if (runs[end].op->kind == ActionKind::Move) ++m;
    }
    run_fused(g, k, end);
    g.moves = m;
    k = end;
  }
  for (BlockState& b : prog.blocks)
    if (b.once && active(b, t, dt)) b.fired = true;
}

void Simulation::step() {
  for (std::size_t gi = 0; gi < s_->groups.size(); ++gi) s_->step_group(gi);
  ++s_->step;
}

double Simulation::dt() const { return s_->dt; }
double Simulation::time() const { return static_cast<double>(s_->step) * s_->dt; }
std::int64_t Simulation::step_index() const { return s_->step; }
std::uint64_t Simulation::seed() const { return s_->seed; }
ParticleGroup& Simulation::group(std::size_t i) { return s_->groups[i]; }
const ParticleGroup& Simulation::group(std::size_t i) const { return s_->groups[i]; }
std::size_t Simulation::group_count() const { return s_->groups.size(); }

void Simulation::snapshot_into(Track& track) const {
  for (const ParticleGroup& g : s_->groups) {
    if (g.pieces) continue;
    auto it = std::find_if(track.groups.begin(), track.groups.end(),
                           [&](const ParticleTrack& p) { return p.group == g.name; });
    if (it == track.groups.end()) {
      track.groups.push_back({g.name, {}});
      it = track.groups.end() - 1;
    }
    it->frames.push_back(g.snapshot());
  }
}

}  // namespace shardkit::sim::detail
