// Domains: every solid domain's samples lie inside it (a property test over many
// draws), sizes are measures (Disc: its area), and the fixed defects (Line is a
// segment).
#include <cmath>

#include <gtest/gtest.h>

#include "domains.h"
#include "sim_test_util.h"

namespace shardkit::sim::test {
namespace {

using D = DomainKind;
using detail::Domain;
using detail::Draws;

Domain compile(const DomainSpec& s) {
  Result<Domain> d = Domain::compile(s, nullptr);
  EXPECT_TRUE(d.ok()) << (d.ok() ? "" : d.error().message);
  return d.ok() ? d.value() : Domain{};
}

std::vector<DomainSpec> solid_domains() {
  return {
      domain(D::Point, {v3(1, 2, 3)}),
      domain(D::Line, {v3(0, 0, 0), v3(1, 2, -1)}),
      domain(D::Triangle, {v3(0, 0, 0), v3(1, 0, 0), v3(0.2, 1, 0.5)}),
      domain(D::Rectangle, {v3(1, 1, 1), v3(2, 0, 0), v3(0, 0.5, 1)}),
      domain(D::Disc, {v3(0, 1, 0), v3(1, 1, 0), 2.0, 0.5}),
      domain(D::Plane, {v3(0, 1, 0), v3(0, 1, 1)}),
      domain(D::Box, {v3(1, 2, 3), v3(-1, 0, 0)}),
      domain(D::Cylinder, {v3(0, 0, 0), v3(0, 3, 1), 1.0, 0.25}),
      domain(D::Cone, {v3(0, 0, 0), v3(1, 1, 1), 1.5, 0.5}),
      domain(D::Sphere, {v3(1, 1, 1), 2.0, 1.0}),
      union_of({domain(D::Box, {v3(0, 0, 0), v3(1, 1, 1)}), domain(D::Sphere, {v3(5, 0, 0), 1.0}),
                domain(D::Disc, {v3(0, 9, 0), v3(0, 1, 0), 1.0})}),
  };
}

TEST(ParticleDomains, GeneratedSamplesAreContained) {
  detail::ActionKey key = detail::ActionKey::make(7, 0, 0, 0);
  for (const DomainSpec& spec : solid_domains()) {
    Domain d = compile(spec);
    for (std::uint64_t i = 0; i < 20000; ++i) {
      Draws draws(key, i);
      Vec3 p = d.generate(draws);
      // Through the particles' float storage too, as actions see them.
      Vec3 pf{static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z)};
      ASSERT_TRUE(d.contains(p, draws)) << detail::domain_info(spec.kind).name << " sample " << i;
      ASSERT_TRUE(d.contains(pf, draws)) << detail::domain_info(spec.kind).name << " float sample " << i;
    }
  }
}

TEST(ParticleDomains, OutsidePointsAreNotContained) {
  detail::ActionKey key = detail::ActionKey::make(7, 0, 0, 0);
  Draws draws(key, 0);
  EXPECT_FALSE(compile(domain(D::Sphere, {v3(0, 0, 0), 2.0, 1.0})).contains({0.5, 0, 0}, draws));  // in the hole
  EXPECT_FALSE(compile(domain(D::Box, {v3(0, 0, 0), v3(1, 1, 1)})).contains({1.01, 0.5, 0.5}, draws));
  EXPECT_FALSE(compile(domain(D::Plane, {v3(0, 0, 0), v3(0, 1, 0)})).contains({0, -0.01, 0}, draws));
  EXPECT_FALSE(compile(domain(D::Disc, {v3(0, 0, 0), v3(0, 1, 0), 1.0})).contains({0.5, 0.01, 0}, draws));
  EXPECT_FALSE(compile(domain(D::Cone, {v3(0, 0, 0), v3(0, 2, 0), 1.0})).contains({0.8, 1, 0}, draws));
  EXPECT_TRUE(compile(domain(D::Cone, {v3(0, 0, 0), v3(0, 2, 0), 1.0})).contains({0.4, 1, 0}, draws));
  EXPECT_FALSE(compile(domain(D::Triangle, {v3(0, 0, 0), v3(1, 0, 0), v3(0, 1, 0)})).contains({0.6, 0.6, 0}, draws));
}

TEST(ParticleDomains, LineContainsTheSegmentNotTheRay) {
  detail::ActionKey key = detail::ActionKey::make(7, 0, 0, 0);
  Draws draws(key, 0);
  Domain line = compile(domain(D::Line, {v3(0, 0, 0), v3(1, 0, 0)}));
  EXPECT_TRUE(line.contains({0.5, 0, 0}, draws));
  EXPECT_FALSE(line.contains({1.5, 0, 0}, draws));  // on the API's ray
  EXPECT_FALSE(line.contains({-0.5, 0, 0}, draws));
}

TEST(ParticleDomains, SizesAreMeasures) {
  EXPECT_NEAR(compile(domain(D::Disc, {v3(0, 0, 0), v3(0, 0, 1), 2.0, 1.0})).size(), 3 * M_PI, 1e-12);  // API: 1
  EXPECT_NEAR(compile(domain(D::Sphere, {v3(0, 0, 0), 1.0})).size(), 4 * M_PI / 3, 1e-12);
  EXPECT_NEAR(compile(domain(D::Box, {v3(0, 0, 0), v3(1, 2, 3)})).size(), 6, 1e-12);
  EXPECT_NEAR(compile(domain(D::Triangle, {v3(0, 0, 0), v3(2, 0, 0), v3(0, 2, 0)})).size(), 2, 1e-12);
  EXPECT_NEAR(compile(domain(D::Cone, {v3(0, 0, 0), v3(0, 3, 0), 1.0})).size(), M_PI, 1e-12);
}

TEST(ParticleDomains, UnionPicksMembersBySize) {
  // A unit box and a disc of area 3: 1 in 4 samples from the box.
  Domain u = compile(union_of({domain(D::Box, {v3(0, 0, 0), v3(1, 1, 1)}),
                               domain(D::Disc, {v3(10, 0, 0), v3(0, 1, 0), std::sqrt(3 / M_PI)})}));
  detail::ActionKey key = detail::ActionKey::make(3, 0, 0, 0);
  int in_box = 0, n = 20000;
  for (int i = 0; i < n; ++i) {
    Draws d(key, i);
    in_box += u.generate(d).x < 5 ? 1 : 0;
  }
  EXPECT_NEAR(in_box / double(n), 0.25, 0.015);
}

TEST(ParticleDomains, BlobIsGaussian) {
  Domain b = compile(domain(D::Blob, {v3(1, 2, 3), 0.5}));
  detail::ActionKey key = detail::ActionKey::make(3, 0, 0, 0);
  double sx = 0, sxx = 0;
  int n = 20000;
  for (int i = 0; i < n; ++i) {
    Draws d(key, i);
    double x = b.generate(d).x;
    sx += x;
    sxx += x * x;
  }
  double mean = sx / n, var = sxx / n - mean * mean;
  EXPECT_NEAR(mean, 1, 0.02);
  EXPECT_NEAR(std::sqrt(var), 0.5, 0.02);
}

TEST(ParticleDomains, BadGeometryIsAnInputError) {
  EXPECT_FALSE(Domain::compile(domain(D::Plane, {v3(0, 0, 0), v3(0, 0, 0)}), nullptr).ok());
  EXPECT_FALSE(Domain::compile(domain(D::Sphere, {v3(0, 0, 0), 1.0, 2.0}), nullptr).ok());
  EXPECT_FALSE(Domain::compile(domain(D::Triangle, {v3(0, 0, 0), v3(1, 0, 0), v3(2, 0, 0)}), nullptr).ok());
  EXPECT_FALSE(Domain::compile(domain(D::Cylinder, {v3(1, 1, 1), v3(1, 1, 1), 1.0}), nullptr).ok());
}

}  // namespace
}  // namespace shardkit::sim::test
