// simulate's hot loop: 1,000,000 particles under Gravity, Damping, Bounce on a
// plane and Move at dt = 1/60, timed per step. tests/bench/numpy_particles.py runs
// the same steps with numpy (docs/performance.md, "simulate: 1,000,000 particles").
//
//   particles_bench [--particles N] [--steps S] [--threads T]   (T = 0: 1 and 2)
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "rng.h"
#include "simulation.h"
#include "shardkit/timer.h"

using namespace shardkit;
using namespace shardkit::sim;

namespace {

Value dom(DomainKind kind, std::vector<Value> args) {
  DomainSpec d;
  d.kind = kind;
  d.args = std::move(args);
  return std::vector<DomainSpec>{d};
}

ActionCall call(ActionKind kind, std::vector<Value> args) {
  ActionCall c;
  c.kind = kind;
  c.args = std::move(args);
  return c;
}

Script bench_script(std::size_t n) {
  Script s;
  s.fps = 60;
  GroupSpec g;
  g.name = "bench";
  g.capacity = n;
  double inf = 1.0 / 0.0;
  g.steps = {
      call(ActionKind::Gravity, {Vec3{0, -9.8, 0}}),
      call(ActionKind::Damping, {Vec3{0.99, 0.99, 0.99}, 0.0, inf}),
      call(ActionKind::Bounce, {0.1, 0.6, 0.0, dom(DomainKind::Plane, {Vec3{0, 0, 0}, Vec3{0, 1, 0}})}),
      call(ActionKind::Move, {true, true}),
  };
  s.groups.push_back(std::move(g));
  return s;
}

// Positions in [-10, 10] x [0, 20] x [-10, 10], velocities in [-5, 5]^3, from the
// keyed generator (particle i's draws), so every run starts from the same state.
void fill(sim::detail::ParticleGroup& g, std::size_t n) {
  g.reserve(n);
  sim::detail::ActionKey key = sim::detail::ActionKey::make(1, 0, -1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    sim::detail::Draws d(key, i);
    sim::detail::ParticleInit p;
    p.position = {d.uniform() * 20 - 10, d.uniform() * 20, d.uniform() * 20 - 10};
    p.velocity = {d.uniform() * 10 - 5, d.uniform() * 10 - 5, d.uniform() * 10 - 5};
    g.append(p);
  }
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

int run(std::size_t n, int steps, unsigned threads) {
  Result<sim::detail::Simulation> sim =
      sim::detail::Simulation::create(bench_script(n), {.seed = 1, .threads = threads, .pieces = nullptr});
  if (!sim) {
    std::fprintf(stderr, "particles_bench: %s\n", sim.error().message.c_str());
    return 1;
  }
  fill(sim->group(0), n);
  for (int k = 0; k < 5; ++k) sim->step();  // warm caches and the pool
  std::vector<double> ms;
  for (int k = 0; k < steps; ++k) {
    const SteadyTime t0 = now();
    sim->step();
    ms.push_back(ms_since(t0));
  }
  // A checksum keeps the work observable and shows both thread counts agree.
  double sum = 0;
  const auto& g = sim->group(0);
  for (std::size_t i = 0; i < g.size(); ++i) sum += g.pos.y[i] + g.vel.y[i];
  std::printf("particles_bench: %zu particles, %d steps, %u thread%s: median %.2f ms/step (min %.2f)  checksum %.6e\n",
              n, steps, threads, threads == 1 ? "" : "s", median(ms), *std::min_element(ms.begin(), ms.end()), sum);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::size_t n = 1000000;
  int steps = 200;
  unsigned threads = 0;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--particles")) n = std::strtoull(argv[i + 1], nullptr, 10);
    else if (!std::strcmp(argv[i], "--steps")) steps = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--threads")) threads = static_cast<unsigned>(std::atoi(argv[i + 1]));
    else {
      std::fprintf(stderr, "usage: particles_bench [--particles N] [--steps S] [--threads T]\n");
      return 2;
    }
  }
  if (steps < 1) steps = 1;
  if (threads != 0) return run(n, steps, threads);
  return run(n, steps, 1) | run(n, steps, 2);
}
