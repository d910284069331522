// Voronoi cells, seed points, impact clusters and slices on procedural shapes with
// known answers.
#include <algorithm>
#include <cmath>
#include <map>

#include <gtest/gtest.h>

#include "cells/voronoi_cut.h"
#include "invariants.h"
#include "shapes.h"
#include "shardkit/fracture/fracture.h"
#include "weld.h"

namespace shardkit::test {
namespace {

using fracture::FractureOutput;
using fracture::FractureSettings;

FractureOutput run(const Mesh& mesh, FractureSettings settings) {
  Result<FractureOutput> out = fracture::fracture_model(as_model(mesh), settings);
  EXPECT_TRUE(out.ok()) << (out.ok() ? "" : out.error().message);
  return out.ok() ? std::move(out.value()) : FractureOutput{};
}

void expect_closed_parts_conserving_volume(const FractureOutput& out) {
  for (const Part& p : out.scene.parts) {
    EXPECT_TRUE(IsClosedOriented(p.mesh)) << p.name;
    EXPECT_TRUE(p.closed) << p.name;
    EXPECT_GT(p.volume, 0) << p.name;
  }
  EXPECT_LE(out.volume_error, 1e-9);
}

// Points spread through [lo, hi]^3 on a scrambled lattice: fixed, distinct, generic.
std::vector<Vec3> scattered(std::size_t n, double lo, double hi) {
  std::vector<Vec3> points;
  for (std::size_t k = 0; k < n; ++k) {
    auto f = [&](double a) { return std::fmod(a * static_cast<double>(k + 1), 1.0); };
    points.push_back({lo + (hi - lo) * f(0.7548776662466927), lo + (hi - lo) * f(0.5698402909980532),
                      lo + (hi - lo) * f(0.3141592653589793)});
  }
  return points;
}

// Each part's neighbours, as a map part -> area.
std::vector<std::map<int, double>> neighbour_maps(const FractureOutput& out) {
  std::vector<std::map<int, double>> maps;
  for (const Part& p : out.scene.parts) {
    maps.emplace_back();
    for (const Part::Neighbour& n : p.neighbours) maps.back()[n.part] = n.area;
  }
  return maps;
}

TEST(CellFracture, ConvexInputWithNInteriorSeedsGivesNParts) {
  FractureSettings settings;
  settings.seed_points = scattered(40, 0.02, 0.98);
  FractureOutput out = run(cube_mesh({0, 0, 0}, {1, 1, 1}), settings);
  ASSERT_EQ(out.scene.parts.size(), 40u);
  expect_closed_parts_conserving_volume(out);
  EXPECT_NEAR(out.part_volume_sum, 1.0, 1e-12);
  EXPECT_EQ(out.seeds, 40u);
  EXPECT_EQ(out.seeds_outside, 0u);
}

TEST(CellFracture, VoronoiCountFillsTheVolume) {
  FractureSettings settings;
  settings.voronoi_count = 30;
  settings.seed = 7;
  FractureOutput out = run(uv_sphere_mesh({0, 0, 0}, 1, 16, 32), settings);
  ASSERT_EQ(out.scene.parts.size(), 30u);  // convex: every cell is one piece
  expect_closed_parts_conserving_volume(out);
  for (const Part& p : out.scene.parts) EXPECT_GT(p.cap_count, 0) << p.name;
}

TEST(CellFracture, TwoCellsOfACubeShareTheMiddleFace) {
  FractureSettings settings;
  settings.seed_points = {{0.25, 0.5, 0.5}, {0.75, 0.5, 0.5}};
  FractureOutput out = run(cube_mesh({0, 0, 0}, {1, 1, 1}), settings);
  ASSERT_EQ(out.scene.parts.size(), 2u);
  expect_closed_parts_conserving_volume(out);
  EXPECT_NEAR(out.scene.parts[0].volume, 0.5, 1e-11);  // seeds move by 2^-40 of the box (cells/voronoi_cut.cpp, untied)
  ASSERT_EQ(out.scene.parts[0].neighbours.size(), 1u);
  ASSERT_EQ(out.scene.parts[1].neighbours.size(), 1u);
  EXPECT_EQ(out.scene.parts[0].neighbours[0].part, 1);
  EXPECT_EQ(out.scene.parts[1].neighbours[0].part, 0);
  EXPECT_NEAR(out.scene.parts[0].neighbours[0].area, 1.0, 1e-11);
  EXPECT_EQ(out.scene.parts[0].neighbours[0].area, out.scene.parts[1].neighbours[0].area);
  EXPECT_EQ(out.scene.parts[0].cap_count, 1);
}

TEST(CellFracture, UShapeCellSpanningBothArmsGivesTwoParts) {
  // The upper cell's seed sits in the gap between the arms (outside the mesh); the
  // bisector z = 1.5 cuts both arms, so that cell holds two separate pieces.
  FractureSettings settings;
  settings.seed_points = {{1.5, 0.5, 2.5}, {1.5, 0.5, 0.5}};
  FractureOutput out = run(u_shape_mesh(), settings);
  ASSERT_EQ(out.scene.parts.size(), 3u);
  expect_closed_parts_conserving_volume(out);
  EXPECT_EQ(out.seeds_outside, 1u);
  int upper = 0;
  for (const Part& p : out.scene.parts)
    if (p.centre_of_mass.z > 1.5) {
      ++upper;
      EXPECT_NEAR(p.volume, 1.5, 1e-10);
      ASSERT_EQ(p.neighbours.size(), 1u);  // only the lower part
      EXPECT_NEAR(p.neighbours[0].area, 1.0, 1e-10);
    }
  EXPECT_EQ(upper, 2);
}

TEST(CellFracture, AdjacencyIsSymmetricWithEqualAreas) {
  FractureSettings settings;
  settings.voronoi_count = 25;
  FractureOutput out = run(torus_mesh(1.0, 0.35, 48, 24), settings);
  expect_closed_parts_conserving_volume(out);
  const auto maps = neighbour_maps(out);
  std::size_t pairs = 0;
  for (std::size_t p = 0; p < maps.size(); ++p)
    for (const auto& [q, area] : maps[p]) {
      ASSERT_TRUE(maps[q].count(static_cast<int>(p))) << p << " " << q;
      EXPECT_EQ(maps[q].at(static_cast<int>(p)), area);
      EXPECT_GT(area, 0);
      ++pairs;
    }
  EXPECT_GT(pairs, 2 * out.scene.parts.size() - 2);  // connected: at least a tree's worth
}

// The caps of two neighbouring cells are the same triangles with the same vertex
// doubles, facing opposite ways (checked before parts are moved to their pivots).
TEST(CellFracture, NeighbouringCapsShareIdenticalVertices) {
  using namespace fracture::detail;
  const Mesh sphere = uv_sphere_mesh({0.1, -0.2, 0.3}, 2.0, 20, 40);
  WeldStats stats;
  WorkMesh mesh = weld_exact(sphere, stats, Parallel(1));
  const std::vector<Vec3> seeds = scattered(20, -1.2, 1.2);
  const std::uint32_t cap_base = 1;
  mesh.closed = true;
  CellMeshes cells = cut_into_cells({mesh}, seeds, cap_base, Parallel(2));
  using Corners = std::array<Vec3, 3>;
  auto key = [](Corners c) {  // rotated to start at the smallest corner
    auto less = [](const Vec3& a, const Vec3& b) { return std::tie(a.x, a.y, a.z) < std::tie(b.x, b.y, b.z); };
    while (less(c[1], c[0]) || less(c[2], c[0])) std::rotate(c.begin(), c.begin() + 1, c.end());
    return std::array<double, 9>{c[0].x, c[0].y, c[0].z, c[1].x, c[1].y, c[1].z, c[2].x, c[2].y, c[2].z};
  };
  std::map<std::pair<std::uint32_t, std::array<double, 9>>, int> faces;  // (face, corners) -> cell side
  std::size_t caps = 0;
  for (std::size_t c = 0; c < cells.cells.size(); ++c) {
    const WorkMesh& m = cells.cells[c];
    for (std::size_t t = 0; t < m.triangles.size(); ++t) {
      if (m.materials[t] < cap_base) continue;
      const std::uint32_t face = cells.cap_faces[c][m.materials[t] - cap_base];
      Corners corners{m.positions[m.triangles[t][0]], m.positions[m.triangles[t][1]], m.positions[m.triangles[t][2]]};
      const bool first = cells.face_seeds[face][0] == cells.cell_seeds[c];
      if (!first) std::swap(corners[1], corners[2]);  // the other cell's triangle, reversed
      faces[{face, key(corners)}] += first ? 1 : 2;
      ++caps;
    }
  }
  ASSERT_GT(caps, 100u);
  for (const auto& [k, sides] : faces) EXPECT_EQ(sides, 3) << "face " << k.first << ": a cap triangle with no exact twin";
}

TEST(CellFracture, HollowSphereKeepsItsVoid) {
  FractureSettings settings;
  settings.voronoi_count = 12;
  const Mesh hollow = hollow_sphere_mesh(1.0, 0.5, 16, 32);
  FractureOutput out = run(hollow, settings);
  expect_closed_parts_conserving_volume(out);
  EXPECT_NEAR(out.part_volume_sum, out.input.volume, 1e-12);
}

// Each input solid is cut on its own (as plane mode does), so solids inside one
// another stay separate, closed parts.
TEST(CellFracture, NestedSolidsStaySeparateParts) {
  const Mesh outer = uv_sphere_mesh({0, 0, 0}, 1.0, 12, 24);
  FractureSettings settings;
  settings.voronoi_count = 10;
  FractureOutput out = run(merged(outer, transformed(outer, 0.3, {0, 0, 0})), settings);
  expect_closed_parts_conserving_volume(out);
  EXPECT_GT(out.scene.parts.size(), 10u);
}

// Seeds pick a solid by volume before they are placed, so solids that fill a tiny
// share of their bounding box are sampled as readily as one big one.
TEST(CellFracture, SparseSolidsAreSampledByVolume) {
  FractureSettings settings;
  settings.voronoi_count = 8;
  FractureOutput out = run(voxel_mesh({{0, 0, 0}, {60, 60, 60}}, 1.0), settings);
  expect_closed_parts_conserving_volume(out);
  EXPECT_GE(out.scene.parts.size(), 8u);
}

// Seeds on the mesh's own lattice: mesh edges through Voronoi edges, eight seeds on
// one sphere. The seeds' tiny fixed move (cells/voronoi_cut.cpp, untied) leaves no exact tie, so the
// cells of a grid of centres are the grid's bricks.
TEST(CellFracture, LatticeSeedsOnALatticeMeshGiveTheBricks) {
  FractureSettings settings;
  for (double x : {0.25, 0.75})
    for (double y : {0.25, 0.75})
      for (double z : {0.25, 0.75}) settings.seed_points.push_back({x, y, z});
  FractureOutput out = run(cube_mesh({0, 0, 0}, {1, 1, 1}), settings);
  ASSERT_EQ(out.scene.parts.size(), 8u);
  expect_closed_parts_conserving_volume(out);
  EXPECT_EQ(out.seeds_outside, 0u);
  for (const Part& p : out.scene.parts) {
    EXPECT_NEAR(p.volume, 0.125, 1e-11) << p.name;
    ASSERT_EQ(p.neighbours.size(), 3u) << p.name;  // the face neighbours; edge and corner contacts have no area
    for (const Part::Neighbour& n : p.neighbours) EXPECT_NEAR(n.area, 0.25, 1e-11);
  }
}

TEST(CellFracture, MaxPartsRefusesBeforeWorking) {
  FractureSettings settings;
  settings.voronoi_count = 50;
  settings.max_parts = 10;
  Result<FractureOutput> out = fracture::fracture_model(as_model(cube_mesh({0, 0, 0}, {1, 1, 1})), settings);
  ASSERT_FALSE(out.ok());
  EXPECT_EQ(out.error().message, "50 seeds make at least as many parts, more than the limit of 10 (--max-parts)");
  settings.voronoi_count = 0;
  settings.slices = fracture::SliceGrid{{4, 4, 4}};
  out = fracture::fracture_model(as_model(cube_mesh({0, 0, 0}, {1, 1, 1})), settings);
  ASSERT_FALSE(out.ok());
  EXPECT_EQ(out.error().message, "slices of 4x4x4 make more parts than the limit of 10 (--max-parts)");
}

TEST(CellFracture, ImpactClustersSmallPiecesNearIt) {
  FractureSettings settings;
  settings.voronoi_count = 60;
  settings.impact = fracture::Impact{{0.6, 0, 0}, 0.4};
  FractureOutput out = run(uv_sphere_mesh({0, 0, 0}, 1, 16, 32), settings);
  expect_closed_parts_conserving_volume(out);
  double near = 0, far = 0;
  int near_count = 0, far_count = 0;
  for (const Part& p : out.scene.parts) {
    const bool in = length(p.centre_of_mass - Vec3{0.6, 0, 0}) < 0.4;
    (in ? near : far) += p.volume;
    ++(in ? near_count : far_count);
  }
  ASSERT_GT(near_count, 10);
  ASSERT_GT(far_count, 3);
  EXPECT_LT(near / near_count * 4, far / far_count);  // at least four times smaller on average
}

TEST(CellFracture, DuplicateSeedsAreDroppedWithOneWarning) {
  FractureSettings settings;
  settings.seed_points = {{0.25, 0.5, 0.5}, {0.75, 0.5, 0.5}, {0.25, 0.5, 0.5}, {0.25, 0.5, 0.5}, {3, 3, 3}};
  FractureOutput out = run(cube_mesh({0, 0, 0}, {1, 1, 1}), settings);
  EXPECT_EQ(out.seeds, 3u);
  EXPECT_EQ(out.duplicate_seeds, 2u);
  EXPECT_EQ(out.seeds_outside, 1u);
  EXPECT_EQ(out.scene.parts.size(), 2u);  // the far seed's cell misses the cube
  EXPECT_EQ(std::count(out.warnings.begin(), out.warnings.end(), "2 repeated seed points were dropped"), 1);
  EXPECT_EQ(std::count(out.warnings.begin(), out.warnings.end(), "1 seed points lie outside the mesh"), 1);
}

TEST(CellFracture, OpenInputIsCutAsASurfaceWithoutCapsButItsClosedSolidsAreCapped) {
  Mesh box = cube_mesh({0, 0, 0}, {1, 1, 1});
  box.triangles.resize(box.triangles.size() - 2);  // without its x = 1 face
  const Mesh both = merged(box, cube_mesh({0, 0, 2}, {1, 1, 3}));
  FractureSettings settings;
  settings.seed_points = {{0.5, 0.25, 0.5}, {0.5, 0.75, 0.5}};  // the bisector y = 0.5
  FractureOutput out = run(both, settings);
  ASSERT_EQ(out.scene.parts.size(), 4u);
  for (const Part& p : out.scene.parts) {
    const bool closed_cube = p.centre_of_mass.z > 2;
    EXPECT_EQ(p.closed, closed_cube) << p.name;
    EXPECT_EQ(p.cap_count, closed_cube ? 1 : 0) << p.name;
    if (closed_cube) {
      EXPECT_NEAR(p.volume, 0.5, 1e-11);
    }
  }
  // The open box's cut is a U, which runs off its open side: left uncapped and counted.
  EXPECT_EQ(out.open_cut_chains, 1u);
  EXPECT_EQ(std::count(out.warnings.begin(), out.warnings.end(),
                       "1 cut chains end on an open boundary of the mesh (or run on into another cell face) "
                       "and were left uncapped"),
            1);
}

// An open tube cut across: the cut is a closed loop within one face, so both halves
// get a cap there, as plane mode caps loops that close; the tube's own ends stay open.
TEST(CellFracture, OpenTubeGetsCapsWhereItsCutLoopCloses) {
  Mesh tube;
  const int n = 24;
  for (int k = 0; k < 2; ++k)
    for (int i = 0; i < n; ++i) {
      const double a = 2 * 3.14159265358979323846 * i / n;
      tube.positions.push_back({std::cos(a), std::sin(a), 2.0 * k});
    }
  for (std::uint32_t i = 0; i < n; ++i) {
    const std::uint32_t j = (i + 1) % n;
    tube.triangles.push_back({i, j, j + n});
    tube.triangles.push_back({i, j + n, i + n});
  }
  tube.triangle_material.assign(tube.triangles.size(), 0);
  FractureSettings settings;
  settings.seed_points = {{0, 0, 0.5}, {0, 0, 1.5}};  // the bisector z = 1
  FractureOutput out = run(tube, settings);
  ASSERT_EQ(out.scene.parts.size(), 2u);
  for (const Part& p : out.scene.parts) {
    EXPECT_FALSE(p.closed);
    EXPECT_EQ(p.cap_count, 1) << p.name;
  }
  EXPECT_EQ(out.open_cut_chains, 0u);
  ASSERT_EQ(out.scene.parts[0].neighbours.size(), 1u);
  EXPECT_NEAR(out.scene.parts[0].neighbours[0].area, 0.5 * n * std::sin(2 * 3.14159265358979323846 / n), 1e-9);
}

TEST(CellFracture, SameBitsForAnyThreadCount) {
  FractureSettings settings;
  settings.voronoi_count = 40;
  settings.seed = 3;
  const Mesh torus = torus_mesh(1.0, 0.4, 64, 32);
  settings.threads = 1;
  const FractureOutput one = run(torus, settings);
  for (unsigned threads : {2u, 3u, 8u}) {
    settings.threads = threads;
    const FractureOutput many = run(torus, settings);
    ASSERT_EQ(many.scene.parts.size(), one.scene.parts.size());
    for (std::size_t i = 0; i < one.scene.parts.size(); ++i) {
      const Part &a = one.scene.parts[i], &b = many.scene.parts[i];
      EXPECT_EQ(a.mesh.positions, b.mesh.positions) << threads << " threads, " << a.name;
      EXPECT_EQ(a.mesh.triangles, b.mesh.triangles) << threads << " threads, " << a.name;
      EXPECT_EQ(a.centre_of_mass, b.centre_of_mass);
      ASSERT_EQ(a.neighbours.size(), b.neighbours.size());
      for (std::size_t k = 0; k < a.neighbours.size(); ++k) {
        EXPECT_EQ(a.neighbours[k].part, b.neighbours[k].part);
        EXPECT_EQ(a.neighbours[k].area, b.neighbours[k].area);
      }
    }
  }
}

TEST(SliceFracture, GridThroughACubeGivesNxNyNzParts) {
  FractureSettings settings;
  settings.slices = fracture::SliceGrid{{3, 2, 4}};
  FractureOutput out = run(cube_mesh({0, 0, 0}, {1, 1, 1}), settings);
  ASSERT_EQ(out.scene.parts.size(), 24u);
  expect_closed_parts_conserving_volume(out);
  for (const Part& p : out.scene.parts) EXPECT_NEAR(p.volume, 1.0 / 24, 1e-12);
  EXPECT_EQ(out.planes_used.size(), 2u + 1u + 3u);
  // An inner brick touches its six face neighbours (edge and corner contacts have no area).
  for (const Part& p : out.scene.parts) EXPECT_LE(p.neighbours.size(), 6u);
}

TEST(SliceFracture, JitteredGridStillTiles) {
  FractureSettings settings;
  settings.slices = fracture::SliceGrid{{4, 1, 3}, 5.0, 0.1};
  settings.seed = 11;
  FractureOutput out = run(cube_mesh({0, 0, 0}, {2, 1, 1}), settings);
  ASSERT_EQ(out.scene.parts.size(), 12u);
  expect_closed_parts_conserving_volume(out);
  bool tilted = false;
  for (const fracture::Plane& p : out.planes_used) tilted |= (p.a != 0) + (p.b != 0) + (p.c != 0) > 1;
  EXPECT_TRUE(tilted);
  const auto maps = neighbour_maps(out);
  for (std::size_t p = 0; p < maps.size(); ++p)
    for (const auto& [q, area] : maps[p]) EXPECT_EQ(maps[q].at(static_cast<int>(p)), area);
}

TEST(CellFractureErrors, RejectsConflictingPatterns) {
  FractureSettings settings;
  settings.voronoi_count = 5;
  settings.planes = {{1, 0, 0, 0}};
  Result<FractureOutput> out = fracture::fracture_model(as_model(cube_mesh({0, 0, 0}, {1, 1, 1})), settings);
  ASSERT_FALSE(out.ok());
  EXPECT_EQ(out.error().message, "give one pattern: planes, Voronoi cells, seed points or slices");
  settings.planes.clear();
  settings.seed_points = {{0, 0, std::nan("")}};
  settings.voronoi_count = 0;
  out = fracture::fracture_model(as_model(cube_mesh({0, 0, 0}, {1, 1, 1})), settings);
  ASSERT_FALSE(out.ok());
  EXPECT_EQ(out.error().message, "seed point 1 has a non-finite coordinate (NaN or Inf)");
}

}  // namespace
}  // namespace shardkit::test
