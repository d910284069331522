// The engine: creation (Source's fractional rate, capacity, Vertex), particle ids
// and stable compaction, timed blocks, and determinism across thread counts.
#include <algorithm>
#include <cstring>
#include <limits>

#include <gtest/gtest.h>

#include "sim_test_util.h"

namespace shardkit::sim::test {
namespace {

using K = ActionKind;
using D = DomainKind;

Value point(double x, double y, double z) { return arg(domain(D::Point, {v3(x, y, z)})); }

TEST(ParticleEngine, SourceRateKeepsItsFraction) {
  // 100 per second at dt = 1/60: 1 each step plus one more with probability 2/3.
  auto sim = make_sim(script({action(K::Source, {100.0, point(0, 0, 0)})}, 60));
  const int steps = 6000;
  for (int k = 0; k < steps; ++k) sim.step();
  double expected = 100.0 * steps / 60, sd = std::sqrt(steps * (2.0 / 3) * (1.0 / 3));
  EXPECT_NEAR(static_cast<double>(sim.group(0).size()), expected, 4 * sd);
}

TEST(ParticleEngine, SourceWholeRateIsExact) {
  auto sim = make_sim(script({action(K::Source, {120.0, point(0, 0, 0)})}, 60));
  for (int k = 0; k < 10; ++k) sim.step();
  EXPECT_EQ(sim.group(0).size(), 20u);
}

TEST(ParticleEngine, CapacityIsRespected) {
  auto sim = make_sim(script({action(K::Source, {600.0, point(0, 0, 0)}), action(K::Move),
                              action(K::KillOld, {0.1})},
                             60, 25));
  std::size_t largest = 0;
  for (int k = 0; k < 50; ++k) {
    sim.step();
    ASSERT_LE(sim.group(0).size(), 25u);
    largest = std::max(largest, sim.group(0).size());
  }
  EXPECT_EQ(largest, 25u);
  // Kills make room that the Source fills again: 10 a step would make 500.
  EXPECT_GT(sim.group(0).next_id, 50u);
  EXPECT_LT(sim.group(0).next_id, 500u);
}

TEST(ParticleEngine, VertexAddsExactlyOnePerCall) {
  auto sim = make_sim(script({action(K::Vertex, {v3(1, 2, 3)})}, 60));
  for (int k = 0; k < 7; ++k) sim.step();
  ASSERT_EQ(sim.group(0).size(), 7u);
  EXPECT_EQ(sim.group(0).pos.get(6), (Vec3{1, 2, 3}));
}

TEST(ParticleEngine, TimedBlocksRunAtAndDuring) {
  TimedBlock once;
  once.start = 0.5;
  once.once = true;
  once.actions = {action(K::Vertex, {v3(0, 0, 0)})};
  TimedBlock during;
  during.start = 0.25;
  during.end = 0.5;
  during.actions = {action(K::Vertex, {v3(1, 0, 0)})};
  auto sim = make_sim(script({once, during}, 60));
  for (int k = 0; k < 60; ++k) sim.step();
  int at = 0, in = 0;
  for (std::size_t i = 0; i < sim.group(0).size(); ++i) (sim.group(0).pos.x[i] == 0 ? at : in)++;
  EXPECT_EQ(at, 1);
  EXPECT_EQ(in, 15);  // steps starting at 15/60 .. 29/60
}

TEST(ParticleEngine, CompactionIsStable) {
  detail::ParticleGroup g;
  for (int i = 0; i < 10; ++i) add_particle(g, {double(i), 0, 0});
  g.extra.push_back(std::vector<double>(10));
  for (int i = 0; i < 10; ++i) g.extra[0][i] = i * 10;
  std::vector<std::uint8_t> dead(10, 0);
  dead[2] = dead[5] = dead[7] = 1;
  g.compact(dead);
  std::vector<std::uint64_t> want{0, 1, 3, 4, 6, 8, 9};
  ASSERT_EQ(g.id, want);
  for (std::size_t i = 0; i < want.size(); ++i) {
    EXPECT_EQ(g.pos.x[i], static_cast<float>(want[i]));
    EXPECT_EQ(g.extra[0][i], want[i] * 10.0);
  }
}

TEST(ParticleEngine, IdsAreStableThroughKills) {
  // Particles from a box with random velocities; a slab in the middle kills those
  // that fly into it. Survivors keep their ids, their order and their own state.
  Value box = arg(domain(D::Box, {v3(-1, -1, -1), v3(1, 1, 1)}));
  Value speeds = arg(domain(D::Sphere, {v3(0, 0, 0), 3.0}));
  Script s = script({action(K::Source, {3000.0, box}), action(K::Move),
                     action(K::Sink, {true, arg(domain(D::Box, {v3(-0.2, -5, -5), v3(0.2, 5, 5)}))}),
                     action(K::KillOld, {0.5})},
                    60);
  s.groups[0].source.velocity = std::get<std::vector<DomainSpec>>(speeds).front();
  auto sim = make_sim(s, 2);
  Track track;
  for (int k = 0; k < 60; ++k) {
    sim.step();
    sim.snapshot_into(track);
  }
  ASSERT_EQ(track.groups.size(), 1u);
  const auto& frames = track.groups[0].frames;
  std::size_t checked = 0;
  for (std::size_t f = 1; f < frames.size(); ++f) {
    const ParticleSnapshot &a = frames[f - 1], &b = frames[f];
    for (std::size_t i = 1; i < b.id.size(); ++i) ASSERT_LT(b.id[i - 1], b.id[i]) << "creation order";
    // Walk both frames: every id of b that was in a moved by its own velocity.
    std::size_t j = 0;
    for (std::size_t i = 0; i < b.id.size(); ++i) {
      while (j < a.id.size() && a.id[j] < b.id[i]) ++j;
      if (j == a.id.size() || a.id[j] != b.id[i]) continue;
      ASSERT_NEAR(b.position[i].x, a.position[j].x + b.velocity[i].x / 60, 1e-5);
      ASSERT_EQ(b.velocity[i], a.velocity[j]);
      ASSERT_NEAR(b.age[i], a.age[j] + 1.0 / 60, 1e-12);
      ++checked;
    }
    for (const Vec3& p : b.position) ASSERT_FALSE(p.x >= -0.2 && p.x <= 0.2) << "in the sink";
  }
  EXPECT_GT(checked, 10000u);
}

// A script that uses every per-particle action family, random ones included.
Script busy_script() {
  Value box = arg(domain(D::Box, {v3(-2, 0, -2), v3(2, 4, 2)}));
  Value sphere = arg(domain(D::Sphere, {v3(0, 0, 0), 1.0, 0.2}));
  Value blob = arg(domain(D::Blob, {v3(0, 2, 0), 1.0}));
  TimedBlock blast;
  blast.start = 1;
  blast.end = 3;
  blast.actions = {action(K::Explosion, {v3(0, 1, 0), 0.0, 20.0, 0.3, 1e-3, 2.0})};
  Script s = script({action(K::Source, {6000.0, box}), action(K::RandomAccel, {sphere}), action(K::Gravity, {v3(0, -9.8, 0)}),
                     action(K::Jet, {blob, sphere}), action(K::Damping, {v3(0.98, 0.99, 0.97)}),
                     action(K::OrbitPoint, {v3(0, 2, 0), 0.5}), action(K::Vortex, {v3(0, 0, 0), v3(0, 4, 0), 1.5, 1.0, 1.0, 2.0, 3.0}),
                     blast, action(K::SpeedClamp, {0.1, 8.0}),
                     action(K::Bounce, {0.1, 0.6, 0.0, arg(domain(D::Plane, {v3(0, 0, 0), v3(0, 1, 0)}))}),
                     action(K::Bounce, {0.0, 0.8, 0.0, arg(domain(D::Sphere, {v3(1, 1, 1), 0.5}))}),
                     action(K::TargetColor, {v3(1, 0, 0), 0.2, 1.0}), action(K::RandomDisplace, {sphere}),
                     action(K::Move),
                     action(K::Sink, {false, arg(domain(D::Box, {v3(-20, -1, -20), v3(20, 40, 20)}))}),
                     action(K::KillOld, {2.5})},
                    60, 20000);
  s.groups[0].source.velocity = std::get<std::vector<DomainSpec>>(sphere).front();
  // A small second group with the n-body actions.
  GroupSpec nb;
  nb.name = "swarm";
  nb.capacity = 300;
  nb.source.velocity = s.groups[0].source.velocity;
  nb.steps = {action(K::Source, {600.0, box}), action(K::Gravitate, {0.1, 0.01, 2.0}),
              action(K::MatchVelocity, {0.2, 0.01, 1.0}), action(K::Follow, {0.3}),
              action(K::Sort, {v3(0, 0, 10), v3(0, 0, -1)}), action(K::Move)};
  s.groups.push_back(nb);
  return s;
}

void expect_same_bits(const Track& a, const Track& b) {
  ASSERT_EQ(a.groups.size(), b.groups.size());
  for (std::size_t g = 0; g < a.groups.size(); ++g) {
    ASSERT_EQ(a.groups[g].frames.size(), b.groups[g].frames.size());
    for (std::size_t f = 0; f < a.groups[g].frames.size(); ++f) {
      const ParticleSnapshot &x = a.groups[g].frames[f], &y = b.groups[g].frames[f];
      ASSERT_EQ(x.id, y.id) << "group " << g << " frame " << f;
      ASSERT_EQ(0, std::memcmp(x.position.data(), y.position.data(), x.position.size() * sizeof(Vec3)));
      ASSERT_EQ(0, std::memcmp(x.velocity.data(), y.velocity.data(), x.velocity.size() * sizeof(Vec3)));
      ASSERT_EQ(0, std::memcmp(x.color.data(), y.color.data(), x.color.size() * sizeof(Vec3)));
      ASSERT_EQ(0, std::memcmp(x.age.data(), y.age.data(), x.age.size() * sizeof(double)));
      ASSERT_EQ(0, std::memcmp(x.alpha.data(), y.alpha.data(), x.alpha.size() * sizeof(double)));
    }
  }
}

Track run(const Script& s, unsigned threads, std::uint64_t seed, int steps) {
  auto sim = make_sim(s, threads, seed);
  Track t;
  for (int k = 0; k < steps; ++k) {
    sim.step();
    if (k % 10 == 9) sim.snapshot_into(t);
  }
  return t;
}

TEST(ParticleEngine, SameBitsForAnyThreadCount) {
  Script s = busy_script();
  Track one = run(s, 1, 42, 300);
  ASSERT_GT(one.groups[0].frames.back().id.size(), 5000u);  // enough particles for several chunks
  ASSERT_EQ(one.groups[1].frames.back().id.size(), 300u);
  for (unsigned threads : {2u, 3u, 8u}) {
    SCOPED_TRACE(std::to_string(threads) + " threads");
    expect_same_bits(one, run(s, threads, 42, 300));
  }
}

TEST(ParticleEngine, SeedChangesTheResult) {
  Script s = busy_script();
  Track a = run(s, 2, 1, 30), b = run(s, 2, 2, 30);
  const auto &x = a.groups[0].frames.back(), &y = b.groups[0].frames.back();
  bool differ = x.id.size() != y.id.size() ||
                std::memcmp(x.position.data(), y.position.data(), x.position.size() * sizeof(Vec3)) != 0;
  EXPECT_TRUE(differ);
}

TEST(ParticleEngine, TimeIsStepsTimesDt) {
  auto sim = make_sim(script({action(K::Move)}, 60));
  for (int k = 0; k < 120; ++k) sim.step();
  EXPECT_EQ(sim.step_index(), 120);
  EXPECT_EQ(sim.time(), 120 * (1.0 / 60));
}

}  // namespace
}  // namespace shardkit::sim::test
