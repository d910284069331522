// The actions against closed forms (particle-api.md's formulas) and the API defects
// we fix. Each test can fail: the expected values differ from the API's defective
// results or from nearby wrong formulas.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "sim_test_util.h"

namespace shardkit::sim::test {
namespace {

using K = ActionKind;
using D = DomainKind;
const double kInf = std::numeric_limits<double>::infinity();

Value plane_y0() { return arg(domain(D::Plane, {v3(0, 0, 0), v3(0, 1, 0)})); }

TEST(ParticleActions, FreeFallMatchesSemiImplicitEulerSum) {
  const double g = 9.8, y0 = 10, v0 = 2;
  auto sim = make_sim(script({action(K::Gravity, {v3(0, -g, 0)}), action(K::Move)}, 60));
  add_particle(sim.group(0), {0, y0, 0}, {0, v0, 0});
  const double dt = 1.0 / 60;
  for (int n = 1; n <= 120; ++n) {
    sim.step();
    // v_k = v0 - k g dt, y_n = y0 + sum_{k=1..n} v_k dt = y0 + n v0 dt - g dt^2 n (n + 1) / 2.
    double exact = y0 + n * v0 * dt - g * dt * dt * n * (n + 1) / 2.0;
    ASSERT_NEAR(sim.group(0).pos.y[0], exact, 2e-5) << "step " << n;
    ASSERT_NEAR(sim.group(0).vel.y[0], v0 - n * g * dt, 2e-5);
  }
  // Against the continuous solution the error is g dt t / 2 (first order).
  double t = 2.0, continuous = y0 + v0 * t - g * t * t / 2;
  EXPECT_NEAR(sim.group(0).pos.y[0] - continuous, -g * dt * t / 2, 1e-4);
  EXPECT_NEAR(sim.group(0).pos.y[0], continuous, 0.6 * g * dt * t);
}

TEST(ParticleActions, BounceApexFallsByResilienceSquared) {
  const double res = 0.6;
  auto sim = make_sim(script({action(K::Gravity, {v3(0, -9.8, 0)}),
                              action(K::Bounce, {0.0, res, 0.0, plane_y0()}), action(K::Move)},
                             1000));
  add_particle(sim.group(0), {0, 1, 0});
  std::vector<double> apex;
  float prev_vy = 0;
  for (int k = 0; k < 3000 && apex.size() < 3; ++k) {
    sim.step();
    float vy = sim.group(0).vel.y[0];
    if (prev_vy > 0 && vy <= 0) apex.push_back(sim.group(0).pos.y[0]);
    prev_vy = vy;
    ASSERT_GT(sim.group(0).pos.y[0], -0.01) << "fell through the floor";
  }
  ASSERT_EQ(apex.size(), 3u);
  EXPECT_NEAR(apex[0] / 1.0, res * res, 0.01);
  EXPECT_NEAR(apex[1] / apex[0], res * res, 0.01);
  EXPECT_NEAR(apex[2] / apex[1], res * res, 0.02);
}

TEST(ParticleActions, BounceFrictionScalesTangentialVelocity) {
  auto sim = make_sim(script({action(K::Bounce, {0.25, 0.5, 0.0, plane_y0()})}, 60));
  add_particle(sim.group(0), {0, 0.01, 0}, {4, -1, 0});
  sim.step();
  EXPECT_FLOAT_EQ(sim.group(0).vel.x[0], 3.0f);   // vt * (1 - friction)
  EXPECT_FLOAT_EQ(sim.group(0).vel.y[0], 0.5f);   // -vn * resilience
  EXPECT_FLOAT_EQ(sim.group(0).pos.y[0], 0.01f);  // position is not corrected
}

TEST(ParticleActions, OrbitPointKeepsCircularOrbitRadius) {
  // Circular orbit: v^2 / r = magnitude / (r^2 + eps), so magnitude = v^2 (r^2 + eps) / r.
  const double r = 1, v = 1, eps = 1e-3, mag = v * v * (r * r + eps) / r;
  auto sim = make_sim(script({action(K::OrbitPoint, {v3(0, 0, 0), mag, eps}), action(K::Move)}, 600));
  add_particle(sim.group(0), {r, 0, 0}, {0, v, 0});
  double min_r = r, max_r = r;
  int steps = static_cast<int>(2 * M_PI * r / v * 600);  // one period
  for (int k = 0; k < steps; ++k) {
    sim.step();
    double rr = length(sim.group(0).pos.get(0));
    min_r = std::min(min_r, rr);
    max_r = std::max(max_r, rr);
  }
  EXPECT_GT(min_r, r - 3e-3);
  EXPECT_LT(max_r, r + 3e-3);
  // And it went once round: back near the start.
  EXPECT_NEAR(sim.group(0).pos.x[0], r, 0.02);
  EXPECT_NEAR(sim.group(0).pos.y[0], 0, 0.02);
}

TEST(ParticleActions, DampingIsLinearInDt) {
  const double dt = 1.0 / 60;
  auto sim = make_sim(script({action(K::Damping, {v3(0.9, 0.8, 0.5), 0.5})}, 60));
  add_particle(sim.group(0), {0, 0, 0}, {1, 2, -3});
  add_particle(sim.group(0), {0, 0, 0}, {0.1, 0.1, 0.1});  // below min_velocity: untouched
  const int n = 100;
  for (int k = 0; k < n; ++k) sim.step();
  // (1 - (1 - d) dt)^N, which differs from pow(d, N dt) in the third digit.
  EXPECT_NEAR(sim.group(0).vel.x[0], 1 * std::pow(1 - 0.1 * dt, n), 1e-5);
  EXPECT_NEAR(sim.group(0).vel.y[0], 2 * std::pow(1 - 0.2 * dt, n), 1e-5);
  EXPECT_NEAR(sim.group(0).vel.z[0], -3 * std::pow(1 - 0.5 * dt, n), 1e-5);
  EXPECT_EQ(sim.group(0).vel.x[1], 0.1f);
}

TEST(ParticleActions, KillOldIsInclusiveWithoutFloatDrift) {
  // 120 steps of 1/60 make age 2 exactly; the API's float sum gives 1.99999881 and
  // keeps the particle one step too long.
  auto sim = make_sim(script({action(K::Move), action(K::KillOld, {2.0})}, 60));
  add_particle(sim.group(0), {0, 0, 0});
  for (int k = 0; k < 119; ++k) sim.step();
  ASSERT_EQ(sim.group(0).size(), 1u);
  EXPECT_DOUBLE_EQ(sim.group(0).age(0), 119.0 / 60);
  sim.step();
  EXPECT_EQ(sim.group(0).size(), 0u) << "killed on the step its age reaches 2";
}

TEST(ParticleActions, KillOldLessThanKillsTheYoung) {
  auto sim = make_sim(script({action(K::Move), action(K::KillOld, {0.5, true})}, 60));
  detail::ParticleInit old;
  old.age = 1;
  sim.group(0).append(old);
  add_particle(sim.group(0), {0, 0, 0});  // age 0
  sim.step();
  ASSERT_EQ(sim.group(0).size(), 1u);
  EXPECT_EQ(sim.group(0).id[0], 0u);
}

TEST(ParticleActions, SinkKillsOnTheStepItCrosses) {
  // y_k = 1.01 - 0.75 k / 60 first goes below 0 at k = 81.
  auto sim = make_sim(script({action(K::Move), action(K::Sink, {false, plane_y0()})}, 60));
  add_particle(sim.group(0), {0, 1.01, 0}, {0, -0.75, 0});
  for (int k = 0; k < 80; ++k) sim.step();
  ASSERT_EQ(sim.group(0).size(), 1u);
  sim.step();
  EXPECT_EQ(sim.group(0).size(), 0u);
}

TEST(ParticleActions, SinkVelocityTestsTheVelocity) {
  auto sim =
      make_sim(script({action(K::SinkVelocity, {true, arg(domain(D::Sphere, {v3(0, 0, 0), 1.0}))})}, 60));
  add_particle(sim.group(0), {5, 5, 5}, {0.5, 0, 0});
  add_particle(sim.group(0), {0, 0, 0}, {2, 0, 0});
  sim.step();
  ASSERT_EQ(sim.group(0).size(), 1u);
  EXPECT_EQ(sim.group(0).id[0], 1u);
}

TEST(ParticleActions, BoxBounceFlipsOnlyTheCrossedAxis) {
  Value box = arg(domain(D::Box, {v3(-1, -1, -1), v3(1, 1, 1)}));
  auto sim = make_sim(script({action(K::Bounce, {0.0, 1.0, 0.0, box})}, 60));
  add_particle(sim.group(0), {0, 1.01, 0}, {1, -2, 0.5});    // enters through the top face
  add_particle(sim.group(0), {0.99, 0, 0}, {1.2, 0.3, -0.4});  // leaves through +x
  sim.step();
  // The API flips all three components of the first (-1, 2, -0.5).
  EXPECT_FLOAT_EQ(sim.group(0).vel.x[0], 1.0f);
  EXPECT_FLOAT_EQ(sim.group(0).vel.y[0], 2.0f);
  EXPECT_FLOAT_EQ(sim.group(0).vel.z[0], 0.5f);
  EXPECT_FLOAT_EQ(sim.group(0).vel.x[1], -1.2f);
  EXPECT_FLOAT_EQ(sim.group(0).vel.y[1], 0.3f);
  EXPECT_FLOAT_EQ(sim.group(0).vel.z[1], -0.4f);
}

TEST(ParticleActions, SphereBounceUsesTheNormalAtTheHitPoint) {
  Value sphere = arg(domain(D::Sphere, {v3(0, 0, 0), 1.0}));
  auto sim = make_sim(script({action(K::Bounce, {0.0, 1.0, 0.0, sphere})}, 60));
  add_particle(sim.group(0), {0, 0.9, 0}, {30, 0, 0});  // leaves at (sqrt(0.19), 0.9, 0)
  sim.step();
  Vec3 n{std::sqrt(0.19), 0.9, 0};
  Vec3 v{30, 0, 0};
  Vec3 want = v - n * (2 * dot(v, n));  // mirror about the tangent plane at the hit
  Vec3 got = sim.group(0).vel.get(0);
  EXPECT_NEAR(got.x, want.x, 1e-4);
  EXPECT_NEAR(got.y, want.y, 1e-4);  // the API's normal at p, (0, 1, 0), would leave v unchanged
  EXPECT_NEAR(length(got), 30, 1e-4);
}

TEST(ParticleActions, PatchBounceOnlyInsideThePatch) {
  Value disc = arg(domain(D::Disc, {v3(0, 0, 0), v3(0, 1, 0), 1.0, 0.5}));
  auto sim = make_sim(script({action(K::Bounce, {0.0, 1.0, 0.0, disc})}, 60));
  add_particle(sim.group(0), {0.75, 0.01, 0}, {0, -1, 0});  // in the ring
  add_particle(sim.group(0), {0.25, 0.01, 0}, {0, -1, 0});  // in the hole
  sim.step();
  EXPECT_FLOAT_EQ(sim.group(0).vel.y[0], 1.0f);
  EXPECT_FLOAT_EQ(sim.group(0).vel.y[1], -1.0f);
}

TEST(ParticleActions, ExplosionSkipsTheCentreParticle) {
  auto sim = make_sim(script({action(K::Explosion, {v3(1, 2, 3), 1.0, 10.0, 0.5})}, 60));
  add_particle(sim.group(0), {1, 2, 3});
  add_particle(sim.group(0), {2, 2, 3});
  sim.step();
  Vec3 c = sim.group(0).vel.get(0), o = sim.group(0).vel.get(1);
  EXPECT_TRUE(is_finite(c));
  EXPECT_EQ(c, (Vec3{0, 0, 0}));
  // G at r = radius is 1 / (sigma sqrt(2 pi)); dv = magnitude dt G / (r^2 + eps).
  double G = 1 / (0.5 * std::sqrt(2 * M_PI));
  EXPECT_NEAR(o.x, 10.0 / 60 * G / (1 + 1e-3), 1e-6);
  EXPECT_EQ(o.y, 0);
}

TEST(ParticleActions, ExplosionFrontGrowsFromItsBlockStart) {
  // Blast from t = 1 at speed 1: the front passes a particle 0.5 away at t = 1.5.
  TimedBlock blast;
  blast.start = 1;
  blast.end = 10;
  blast.actions = {action(K::Explosion, {v3(0, 0, 0), 0.0, 1.0, 0.02, 1e-3, 1.0})};
  auto sim = make_sim(script({blast}, 60));
  add_particle(sim.group(0), {0.5, 0, 0});
  float prev = 0, best = 0;
  std::int64_t best_step = -1;
  for (int k = 0; k < 180; ++k) {
    sim.step();
    float dv = sim.group(0).vel.x[0] - prev;
    prev = sim.group(0).vel.x[0];
    if (k < 60) {
      ASSERT_EQ(dv, 0) << "before the block";
    }
    if (dv > best) {
      best = dv;
      best_step = k;
    }
  }
  EXPECT_EQ(best_step, 90);  // the step starting at t = 1.5
}

TEST(ParticleActions, OrbitAtTheCentreIsSkipped) {
  auto sim = make_sim(script({action(K::OrbitPoint, {v3(0, 0, 0)}), action(K::OrbitLine, {v3(0, 0, 0), v3(0, 0, 1)})}, 60));
  add_particle(sim.group(0), {0, 0, 0});
  add_particle(sim.group(0), {0, 0, 5});  // on the line, off the point
  sim.step();
  EXPECT_EQ(sim.group(0).vel.get(0), (Vec3{0, 0, 0}));
  EXPECT_TRUE(is_finite(sim.group(0).vel.get(1)));
  EXPECT_LT(sim.group(0).vel.z[1], 0);  // pulled toward the point only
  EXPECT_EQ(sim.group(0).vel.x[1], 0);
}

TEST(ParticleActions, FollowLeavesTheLastParticleAlone) {
  auto sim = make_sim(script({action(K::Follow, {1.0, 1e-3, kInf})}, 60));
  add_particle(sim.group(0), {0, 0, 0});
  add_particle(sim.group(0), {1, 0, 0});
  add_particle(sim.group(0), {1, 2, 0});
  sim.step();
  EXPECT_NEAR(sim.group(0).vel.x[0], 1.0 / 60 / (1 + 1e-3), 1e-7);
  EXPECT_NEAR(sim.group(0).vel.y[1], 1.0 / 60 / (4 + 1e-3), 1e-7);
  EXPECT_EQ(sim.group(0).vel.get(2), (Vec3{0, 0, 0}));  // the API pulls it toward the first
}

TEST(ParticleActions, GravitateAndMatchVelocityAreSymmetric) {
  auto sim = make_sim(script({action(K::Gravitate, {2.0}), action(K::MatchVelocity, {1.0})}, 60));
  add_particle(sim.group(0), {0, 0, 0}, {0, 1, 0});
  add_particle(sim.group(0), {2, 0, 0}, {0, -1, 0});
  sim.step();
  Vec3 a = sim.group(0).vel.get(0), b = sim.group(0).vel.get(1);
  double pull = 2.0 / 60 / (4 + 1e-3);
  // Both matched from the velocities before the action (Jacobi, not in place).
  double m = 1.0 / 60 / (4 + 1e-3);
  EXPECT_NEAR(a.x, pull * (1 - 2 * m), 1e-7);
  EXPECT_NEAR(b.x, -pull * (1 - 2 * m), 1e-7);
  EXPECT_NEAR(a.y, 1 - 2 * m, 1e-7);
  EXPECT_NEAR(b.y, -1 + 2 * m, 1e-7);
}

TEST(ParticleActions, RandomVelocityFromASphereStaysInTheShell) {
  Value shell = arg(domain(D::Sphere, {v3(0, 0, 0), 2.0, 1.0}));
  auto sim = make_sim(script({action(K::RandomVelocity, {shell})}, 60));
  for (int i = 0; i < 5000; ++i) add_particle(sim.group(0), {0, 0, 0});
  sim.step();
  Vec3 mean{};
  double below_mid = 0;
  for (std::size_t i = 0; i < sim.group(0).size(); ++i) {
    double s = length(sim.group(0).vel.get(i));
    ASSERT_GE(s, 1 - 1e-6);
    ASSERT_LE(s, 2 + 1e-6);
    mean = mean + sim.group(0).vel.get(i) / 5000.0;
    below_mid += s < std::cbrt(4.5) ? 1 : 0;  // half the shell's volume lies below cbrt((1 + 8) / 2)
  }
  EXPECT_LT(length(mean), 0.1);
  EXPECT_NEAR(below_mid / 5000, 0.5, 0.03);
}

TEST(ParticleActions, SpeedClampAndTargets) {
  auto sim = make_sim(script({action(K::SpeedClamp, {1.0, 2.0}), action(K::TargetColor, {v3(0, 0, 0), 0.0, 6.0}),
                              action(K::TargetVelocity, {v3(0, 0, 0), 0.0})},
                             60));
  add_particle(sim.group(0), {0, 0, 0}, {0.5, 0, 0});
  add_particle(sim.group(0), {0, 0, 0}, {0, 0, 3});
  add_particle(sim.group(0), {0, 0, 0}, {0, 0, 0});
  sim.step();
  EXPECT_FLOAT_EQ(sim.group(0).vel.x[0], 1.0f);
  EXPECT_FLOAT_EQ(sim.group(0).vel.z[1], 2.0f);
  EXPECT_EQ(sim.group(0).vel.get(2), (Vec3{0, 0, 0}));  // zero stays zero
  EXPECT_FLOAT_EQ(sim.group(0).color.x[0], 0.9f);       // 1 + (0 - 1) * 6 / 60
  EXPECT_FLOAT_EQ(sim.group(0).alpha[0], 0.9f);
}

TEST(ParticleActions, RestoreArrivesAtVertexBWhenTimeRunsOut) {
  // CopyVertexB once at the start, scatter, then Restore over 1 s.
  TimedBlock copy;
  copy.once = true;
  copy.actions = {action(K::CopyVertexB)};
  TimedBlock back;
  back.start = 0.5;
  back.end = 10;
  back.actions = {action(K::Restore, {1.0})};
  auto sim = make_sim(script({copy, back, action(K::Move)}, 60));
  add_particle(sim.group(0), {1, 2, 3}, {3, -1, 2});
  for (int k = 0; k < 30; ++k) sim.step();
  EXPECT_GT(length(sim.group(0).pos.get(0) - Vec3{1, 2, 3}), 1.0);
  for (int k = 0; k < 60; ++k) sim.step();
  Vec3 p = sim.group(0).pos.get(0);
  EXPECT_NEAR(p.x, 1, 0.05);
  EXPECT_NEAR(p.y, 2, 0.05);
  EXPECT_NEAR(p.z, 3, 0.05);
  sim.step();  // time_left <= 0: snapped exactly, velocity zero
  EXPECT_EQ(sim.group(0).pos.get(0), (Vec3{1, 2, 3}));
  EXPECT_EQ(sim.group(0).vel.get(0), (Vec3{0, 0, 0}));
}

TEST(ParticleActions, VortexReplacesVelocityInsideTheFunnel) {
  // Tip at 0, axis +z of length 2, tightness 1, max_radius 1: at a = 0.5 the funnel
  // radius is 0.5.
  auto sim = make_sim(script({action(K::Vortex, {v3(0, 0, 0), v3(0, 0, 2), 1.0, 1.0, 6.0, 12.0, 24.0})}, 60));
  add_particle(sim.group(0), {0.25, 0, 1}, {5, 5, 5});  // inside R
  add_particle(sim.group(0), {0.75, 0, 1}, {0, 0, 0});  // outside R, inside max_radius
  add_particle(sim.group(0), {0.25, 0, 3}, {1, 0, 0});  // beyond the axis: skipped
  sim.step();
  Vec3 in = sim.group(0).vel.get(0), out = sim.group(0).vel.get(1);
  // axis^ up_speed + (axis^ x r_in^) around_speed, times dt: r_in^ = (-1, 0, 0).
  EXPECT_NEAR(in.x, 0, 1e-6);
  EXPECT_NEAR(in.y, -24.0 / 60, 1e-6);
  EXPECT_NEAR(in.z, 12.0 / 60, 1e-6);
  EXPECT_NEAR(out.x, -6.0 / 60, 1e-6);
  EXPECT_EQ(sim.group(0).vel.get(2), (Vec3{1, 0, 0}));
}

TEST(ParticleActions, UnsupportedBounceDomainIsAnInputError) {
  Script s = script({action(K::Bounce, {0.0, 1.0, 0.0, arg(domain(D::Line, {v3(0, 0, 0), v3(1, 0, 0)}))})});
  auto r = detail::Simulation::create(s, {.seed = 1, .threads = 1, .pieces = nullptr});
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().kind, ErrorKind::Input);
  EXPECT_NE(r.error().message.find("Bounce"), std::string::npos);
}

TEST(ParticleActions, PiecesWithoutABackendIsAnInputError) {
  Script s = script({action(K::Source, {10.0, arg(domain(D::Pieces))})});
  EXPECT_FALSE(detail::Simulation::create(s, {.seed = 1, .threads = 1, .pieces = nullptr}).ok());
  Script p = script({action(K::Move)});
  p.groups[0].pieces = true;
  EXPECT_FALSE(detail::Simulation::create(p, {.seed = 1, .threads = 1, .pieces = nullptr}).ok());
}

}  // namespace
}  // namespace shardkit::sim::test
