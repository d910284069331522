// simplified_casters: the shadow pass draws each part simplified within a tolerance
// (cli/render/core/src/shadow_casters.h). What it promises: the surface stays closed
// and near the original (within 3 times the tolerance, measured), seams split for
// normals do not open, and nothing changes at tolerance 0 or where nothing can go.
#include "shadow_casters.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "invariants.h"
#include "shapes.h"

namespace shardkit::render {
namespace {

using shardkit::test::IsClosedOriented;

std::vector<float> flat_positions(const Mesh& m) {
  std::vector<float> out;
  for (const Vec3& p : m.positions) out.insert(out.end(), {float(p.x), float(p.y), float(p.z)});
  return out;
}

std::vector<std::uint32_t> flat_triangles(const Mesh& m) {
  std::vector<std::uint32_t> out;
  for (const auto& t : m.triangles) out.insert(out.end(), t.begin(), t.end());
  return out;
}

// `source`'s vertices with the triangles `indices` gives.
Mesh with_triangles(const Mesh& source, const std::vector<std::uint32_t>& indices) {
  Mesh m;
  m.positions = source.positions;
  for (std::size_t i = 0; i + 2 < indices.size(); i += 3)
    m.triangles.push_back({indices[i], indices[i + 1], indices[i + 2]});
  return m;
}

// Every corner its own vertex, as a flat-shaded mesh is drawn: each triangle's
// corners at the same positions as before, no index shared.
Mesh unwelded(const Mesh& m) {
  Mesh out;
  for (const auto& t : m.triangles) {
    const std::uint32_t first = std::uint32_t(out.positions.size());
    for (std::uint32_t v : t) out.positions.push_back(m.positions[v]);
    out.triangles.push_back({first, first + 1, first + 2});
  }
  return out;
}

// Distance from p to triangle abc (the closest point by regions: Ericson, Real-Time
// Collision Detection, 5.1.5).
double distance_to_triangle(Vec3 p, Vec3 a, Vec3 b, Vec3 c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return length(p - a);
  const Vec3 bp = p - b;
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return length(p - b);
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return length(p - (a + ab * (d1 / (d1 - d3))));
  const Vec3 cp = p - c;
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return length(p - c);
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return length(p - (a + ac * (d2 / (d2 - d6))));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0)
    return length(p - (b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)))));
  const double denom = 1 / (va + vb + vc);
  return length(p - (a + ab * (vb * denom) + ac * (vc * denom)));
}

// The largest distance from a vertex of `original` to the surface `simple`.
double farthest_vertex(const Mesh& original, const Mesh& simple) {
  double worst = 0;
  for (const Vec3& p : original.positions) {
    double nearest = INFINITY;
    for (const auto& t : simple.triangles)
      nearest = std::min(nearest, distance_to_triangle(p, simple.positions[t[0]], simple.positions[t[1]],
                                                       simple.positions[t[2]]));
    worst = std::max(worst, nearest);
  }
  return worst;
}

// A point's distance from the torus of radii 1 and 0.35 around z that torus_mesh samples.
double distance_to_torus(Vec3 p) {
  const double ring = std::sqrt(p.x * p.x + p.y * p.y) - 1;
  return std::abs(std::sqrt(ring * ring + p.z * p.z) - 0.35);
}

const Mesh& dense_torus() {
  static const Mesh torus = shardkit::test::torus_mesh(1, 0.35, 96, 48);  // 9,216 triangles
  return torus;
}

Mesh simplified(const Mesh& m, float tolerance) {
  return with_triangles(m, simplified_casters(flat_positions(m), flat_triangles(m), tolerance));
}

// The tolerance is the simplifier's quadric error, which is not a distance: measured
// here, points of the surface move by up to 2.6 times it, and by less than 3 times it is
// what the shadow tolerance's documentation promises.
constexpr double kMovedAtMost = 3;

TEST(ShadowCasters, ADenseTorusStaysClosedAndNearItsSurfaceOnAThirdOfItsTriangles) {
  const Mesh& torus = dense_torus();
  const float tolerance = 4e-3f;  // the chords of 96 x 48 segments miss the torus by 7.5e-4
  const Mesh simple = simplified(torus, tolerance);
  EXPECT_TRUE(IsClosedOriented(simple));
  EXPECT_LT(simple.triangles.size(), torus.triangles.size() / 3);
  EXPECT_GT(simple.triangles.size(), 100u) << "a torus is not a few triangles within 4e-3";
  EXPECT_LE(farthest_vertex(torus, simple), kMovedAtMost * tolerance);
  const double area = shardkit::test::surface_area(torus);
  EXPECT_NEAR(shardkit::test::signed_volume(simple), shardkit::test::signed_volume(torus), area * tolerance);
}

// The other way round: points of the simplified triangles (a grid of barycentric
// points on each) against the analytic torus, for a mesh dense enough that its own
// chords are 1.7e-4 off it.
TEST(ShadowCasters, TheSimplifiedSurfaceStaysNearTheTorus) {
  const Mesh torus = shardkit::test::torus_mesh(1, 0.35, 200, 100);
  for (float tolerance : {2e-3f, 4e-3f, 8e-3f}) {
    const Mesh simple = simplified(torus, tolerance);
    EXPECT_LT(simple.triangles.size(), torus.triangles.size() / 2) << tolerance;
    double worst = 0;
    for (const auto& t : simple.triangles)
      for (int i = 0; i <= 4; ++i)
        for (int j = 0; i + j <= 4; ++j) {
          const double u = i / 4.0, v = j / 4.0;
          const Vec3 p = simple.positions[t[0]] * (1 - u - v) + simple.positions[t[1]] * u + simple.positions[t[2]] * v;
          worst = std::max(worst, distance_to_torus(p));
        }
    EXPECT_LE(worst, kMovedAtMost * tolerance) << tolerance;
  }
}

// A flat-shaded mesh has no shared vertex: the simplifier would see every edge as a
// border and keep them all, or open the seams. Welded by position, it simplifies as
// the shared mesh does and stays closed.
TEST(ShadowCasters, SeamsSplitForNormalsNeitherOpenNorStopTheSimplification) {
  const Mesh flat = unwelded(dense_torus());
  const Mesh simple = simplified(flat, 4e-3f);
  EXPECT_TRUE(IsClosedOriented(simple));
  EXPECT_EQ(simple.triangles.size(), simplified(dense_torus(), 4e-3f).triangles.size());
}

TEST(ShadowCasters, ToleranceZeroKeepsEveryTriangle) {
  const Mesh& torus = dense_torus();
  const std::vector<std::uint32_t> triangles = flat_triangles(torus);
  EXPECT_EQ(simplified_casters(flat_positions(torus), triangles, 0), triangles);
}

// A cube's corners are all corners: no collapse moves the surface by less than an
// edge, so a tolerance far below that keeps its 12 triangles.
TEST(ShadowCasters, ACubeIsAlreadyAsSimpleAsItGets) {
  const Mesh cube = shardkit::test::cube_mesh({0, 0, 0}, {1, 1, 1});
  const Mesh simple = simplified(cube, 0.01f);
  EXPECT_EQ(simple.triangles.size(), 12u);
  EXPECT_TRUE(IsClosedOriented(simple));
}

}  // namespace
}  // namespace shardkit::render
