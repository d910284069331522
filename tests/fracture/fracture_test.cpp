// Behaviour of plane fracture on procedural shapes with known answers.
#include <algorithm>
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "invariants.h"
#include "shapes.h"
#include "shardkit/fracture/fracture.h"

namespace shardkit::test {
namespace {

using fracture::FractureOutput;
using fracture::FractureSettings;
using fracture::Plane;

FractureOutput cut(const Mesh& mesh, std::vector<Plane> planes, FractureSettings settings = {}) {
  settings.planes = std::move(planes);
  Result<FractureOutput> out = fracture::fracture_model(as_model(mesh), settings);
  EXPECT_TRUE(out.ok()) << (out.ok() ? "" : out.error().message);
  return out.ok() ? std::move(out.value()) : FractureOutput{};
}

std::vector<double> sorted_volumes(const FractureOutput& out) {
  std::vector<double> v;
  for (const Part& p : out.scene.parts) v.push_back(p.volume);
  std::sort(v.begin(), v.end());
  return v;
}

// Every part: closed, oriented, positive volume that matches its mesh, caps present.
void expect_valid_parts(const FractureOutput& out) {
  for (const Part& p : out.scene.parts) {
    EXPECT_TRUE(IsClosedOriented(p.mesh)) << p.name;
    EXPECT_TRUE(p.closed) << p.name;
    EXPECT_GT(p.volume, 0) << p.name;
    EXPECT_NEAR(signed_volume(p.mesh), p.volume, 1e-9 * std::fabs(p.volume)) << p.name;
  }
  EXPECT_LE(out.volume_error, 1e-9);
}

double cap_area(const Part& p, std::uint32_t cap_material) {
  Mesh caps = p.mesh;
  caps.triangles.clear();
  for (std::size_t t = 0; t < p.mesh.triangles.size(); ++t)
    if (p.mesh.triangle_material[t] == cap_material) caps.triangles.push_back(p.mesh.triangles[t]);
  return surface_area(caps);
}

double regular_polygon_area(int n, double radius) { return 0.5 * n * radius * radius * std::sin(2 * std::numbers::pi / n); }

TEST(PlaneFracture, CubeHalvesHaveAnalyticMassProperties) {
  FractureSettings settings;
  settings.density = 2.0;
  FractureOutput out = cut(cube_mesh({0, 0, 0}, {1, 1, 1}), {{0, 0, 1, -0.5}}, settings);
  ASSERT_EQ(out.scene.parts.size(), 2u);
  expect_valid_parts(out);
  for (const Part& p : out.scene.parts) {
    EXPECT_NEAR(p.volume, 0.5, 1e-15);
    EXPECT_NEAR(p.mass, 1.0, 1e-15);
    EXPECT_EQ(p.cap_count, 1);
    EXPECT_NEAR(p.centre_of_mass.x, 0.5, 1e-15);
    EXPECT_NEAR(p.centre_of_mass.y, 0.5, 1e-15);
    // A 1 x 1 x 0.5 box of mass 1: I = m (b^2 + c^2) / 12.
    EXPECT_NEAR(p.inertia[0], (1 + 0.25) / 12, 1e-14);
    EXPECT_NEAR(p.inertia[4], (1 + 0.25) / 12, 1e-14);
    EXPECT_NEAR(p.inertia[8], (1 + 1) / 12.0, 1e-14);
    for (int off : {1, 2, 3, 5, 6, 7}) EXPECT_NEAR(p.inertia[off], 0, 1e-15);
    ASSERT_EQ(p.planes.size(), 1u);
    EXPECT_EQ(p.planes[0], (std::array<double, 4>{0, 0, 1, -0.5}));
  }
  // Ordered by centre of mass: the lower half first.
  EXPECT_NEAR(out.scene.parts[0].centre_of_mass.z, 0.25, 1e-15);
  EXPECT_NEAR(out.scene.parts[1].centre_of_mass.z, 0.75, 1e-15);
  EXPECT_EQ(out.scene.parts[0].name, "part_000");
  EXPECT_EQ(out.scene.parts[1].name, "part_001");
}

TEST(PlaneFracture, UncutCubeInertiaAndPivot) {
  FractureOutput out = cut(cube_mesh({1, 2, 3}, {3, 4, 5}), {});
  ASSERT_EQ(out.scene.parts.size(), 1u);
  const Part& p = out.scene.parts[0];
  EXPECT_DOUBLE_EQ(p.volume, 8);
  EXPECT_EQ(p.centre_of_mass, (Vec3{2, 3, 4}));
  EXPECT_NEAR(p.inertia[0], 8 * (4 + 4) / 12.0, 1e-12);
  EXPECT_EQ(p.cap_count, 0);
  // Positions are relative to the centre of mass.
  for (const Vec3& v : p.mesh.positions) EXPECT_EQ(std::fabs(v.x), 1.0);
}

TEST(PlaneFracture, SphereConservesVolume) {
  Mesh sphere = uv_sphere_mesh({0.1, 0.2, 0.3}, 1.0, 24, 32);
  FractureOutput out = cut(sphere, {{1, 2, 3, -0.4}, {-3, 1, 0.5, 0.2}, {0, 0, 1, -0.31}});
  EXPECT_GE(out.scene.parts.size(), 6u);
  expect_valid_parts(out);
  EXPECT_NEAR(out.part_volume_sum, signed_volume(sphere), 1e-9 * signed_volume(sphere));
}

// The report's input summary: a script that still places planes by hand needs the
// box and the centre of mass without reading the mesh.
TEST(PlaneFracture, DescribesTheInputsBoxAndCentreOfMass) {
  Mesh box = cube_mesh({-1, 2, 3}, {3, 4, 5});
  FractureOutput out = cut(box, {{1, 0, 0, -0.5}, {0, 1, 1, -7.5}});
  EXPECT_EQ(out.input.bbox_min, (Vec3{-1, 2, 3}));
  EXPECT_EQ(out.input.bbox_max, (Vec3{3, 4, 5}));
  ASSERT_TRUE(out.input.has_centre_of_mass);
  EXPECT_NEAR(out.input.centre_of_mass.x, 1, 1e-12);
  EXPECT_NEAR(out.input.centre_of_mass.y, 3, 1e-12);
  EXPECT_NEAR(out.input.centre_of_mass.z, 4, 1e-12);
}

TEST(PlaneFracture, TorusCutAcrossTheTubeGivesAnnulusCaps) {
  const int n = 48, m = 16;
  const double R = 2, r = 0.5;
  FractureOutput out = cut(torus_mesh(R, r, n, m), {{0, 0, 1, 0}});
  ASSERT_EQ(out.scene.parts.size(), 2u);
  expect_valid_parts(out);
  const double annulus = regular_polygon_area(n, R + r) - regular_polygon_area(n, R - r);
  for (const Part& p : out.scene.parts) {
    EXPECT_EQ(p.cap_count, 1);
    EXPECT_NEAR(cap_area(p, out.scene.interior_material), annulus, 1e-12 * annulus);
  }
}

TEST(PlaneFracture, TorusCutThroughTheAxisGivesTwoArcsWithTwoCapsEach) {
  FractureOutput out = cut(torus_mesh(2, 0.5, 48, 16), {{1, 0, 0, 0.013}});
  ASSERT_EQ(out.scene.parts.size(), 2u);
  expect_valid_parts(out);
  for (const Part& p : out.scene.parts) EXPECT_EQ(p.cap_count, 2);
}

TEST(PlaneFracture, HollowSphereKeepsItsVoid) {
  Mesh hollow = hollow_sphere_mesh(1.0, 0.5, 16, 24);
  FractureOutput whole = cut(hollow, {});
  ASSERT_EQ(whole.scene.parts.size(), 1u);
  EXPECT_NEAR(whole.scene.parts[0].volume, signed_volume(hollow), 1e-12);

  // A plane that misses the void: the lower part keeps it.
  FractureOutput capped = cut(hollow, {{0, 0, 1, -0.8}});
  ASSERT_EQ(capped.scene.parts.size(), 2u);
  expect_valid_parts(capped);
  EXPECT_EQ(capped.scene.parts[0].cap_count, 1);
}

TEST(PlaneFracture, HollowSphereThroughTheVoidGivesAnnulusCaps) {
  FractureOutput out = cut(hollow_sphere_mesh(1.0, 0.5, 16, 24), {{0, 0, 1, 0}});  // through vertices
  ASSERT_EQ(out.scene.parts.size(), 2u);
  expect_valid_parts(out);
  const double annulus = regular_polygon_area(24, 1.0) - regular_polygon_area(24, 0.5);
  for (const Part& p : out.scene.parts) {
    EXPECT_EQ(p.cap_count, 1);
    EXPECT_NEAR(cap_area(p, out.scene.interior_material), annulus, 1e-12);
  }
}

TEST(PlaneFracture, BallInsideAVoidGivesIslandCaps) {
  // Three nested shells: outer solid, void, a core. Caps: an annulus and an island disc.
  Mesh nested = merged(hollow_sphere_mesh(1.0, 0.6, 16, 24), uv_sphere_mesh({}, 0.3, 16, 24));
  FractureOutput out = cut(nested, {{0, 0, 1, -0.05}});
  ASSERT_EQ(out.scene.parts.size(), 4u);
  expect_valid_parts(out);
  for (const Part& p : out.scene.parts) EXPECT_EQ(p.cap_count, 1);
}

TEST(PlaneFracture, UShapeCutAcrossBothArmsGivesThreeParts) {
  FractureOutput out = cut(u_shape_mesh(), {{0, 0, 1, -1.5}});
  ASSERT_EQ(out.scene.parts.size(), 3u);
  expect_valid_parts(out);
  EXPECT_EQ(sorted_volumes(out), (std::vector<double>{1.5, 1.5, 4}));
}

TEST(PlaneFracture, PlaneContainingFacesSplitsAlongThem) {
  // z = 1 holds the floor between the arms and the top of the base.
  FractureOutput out = cut(u_shape_mesh(), {{0, 0, 1, -1}});
  ASSERT_EQ(out.scene.parts.size(), 3u);
  expect_valid_parts(out);
  EXPECT_EQ(sorted_volumes(out), (std::vector<double>{2, 2, 3}));
  for (const Part& p : out.scene.parts) EXPECT_EQ(p.cap_count, p.volume == 3 ? 2 : 1);
}

TEST(PlaneFracture, PlaneTouchingOnlyAFaceCutsNothing) {
  FractureOutput out = cut(cube_mesh({0, 0, 0}, {1, 1, 1}), {{0, 0, 1, -1}, {1, 0, 0, 0}});
  ASSERT_EQ(out.scene.parts.size(), 1u);
  EXPECT_TRUE(out.scene.parts[0].planes.empty());
}

TEST(PlaneFracture, DiagonalPlaneThroughEdgesAndVertices) {
  FractureOutput out = cut(cube_mesh({0, 0, 0}, {1, 1, 1}), {{1, 1, 0, -1}, {1, -1, 0, 0}});
  ASSERT_EQ(out.scene.parts.size(), 4u);
  expect_valid_parts(out);
  for (double v : sorted_volumes(out)) EXPECT_NEAR(v, 0.25, 1e-15);
}

TEST(PlaneFracture, RepeatedPlaneMakesNoSlivers) {
  Mesh sphere = uv_sphere_mesh({}, 1.0, 12, 16);
  Plane p{0.3, -0.2, 1, -0.1};
  FractureOutput once = cut(sphere, {p});
  FractureOutput thrice = cut(sphere, {p, p, {-0.6, 0.4, -2, 0.2}});
  ASSERT_EQ(once.scene.parts.size(), 2u);
  ASSERT_EQ(thrice.scene.parts.size(), 2u);
  EXPECT_EQ(sorted_volumes(once), sorted_volumes(thrice));
}

// Planes through vertices, along edges and containing faces give the same parts at
// any scale. No offset: lattice points times a scale stay exactly on the scaled planes.
TEST(PlaneFracture, ScaleInvarianceOnDegeneratePlanes) {
  const Mesh base = u_shape_mesh();
  const Plane planes[] = {{0, 0, 1, -1.5}, {1, 0, 0, -1}, {1, 1, 1, -2}};
  std::vector<double> reference;
  for (double scale : {1.0, 1e-4, 1e4}) {
    std::vector<Plane> scaled;
    for (const Plane& p : planes) scaled.push_back({p.a, p.b, p.c, p.d * scale});
    FractureOutput out = cut(transformed(base, scale, {}), scaled);
    expect_valid_parts(out);
    std::vector<double> volumes = sorted_volumes(out);
    for (double& v : volumes) v /= scale * scale * scale;
    if (reference.empty()) reference = volumes;
    ASSERT_EQ(volumes.size(), reference.size()) << "scale " << scale;
    for (std::size_t i = 0; i < volumes.size(); ++i) EXPECT_NEAR(volumes[i], reference[i], 1e-9 * reference[i]);
  }
  EXPECT_EQ(reference.size(), 7u);
}

// Far from the origin and at tiny or huge scales, general planes keep every part
// closed and the volume conserved.
TEST(PlaneFracture, ScaleInvarianceFarFromTheOrigin) {
  const Mesh base = uv_sphere_mesh({}, 1.0, 16, 24);
  const Plane planes[] = {{0.3, 1, 0.2, -0.1}, {1, -0.4, 0.1, 0.25}};
  std::size_t reference = 0;
  for (double scale : {1.0, 1e-4, 1e4}) {
    const Vec3 offset{1000 * scale, -70 * scale, 11 * scale};
    std::vector<Plane> moved;
    for (const Plane& p : planes)
      moved.push_back({p.a, p.b, p.c, p.d * scale - (p.a * offset.x + p.b * offset.y + p.c * offset.z)});
    FractureOutput out = cut(transformed(base, scale, offset), moved);
    expect_valid_parts(out);
    if (reference == 0) reference = out.scene.parts.size();
    EXPECT_EQ(out.scene.parts.size(), reference) << "scale " << scale;
  }
  EXPECT_EQ(reference, 4u);
}

TEST(PlaneFracture, ThinWallStaysClosed) {
  FractureOutput out = cut(cube_mesh({0, 0, 0}, {1, 1, 1e-3}), {{1, 0, 0, -0.5}, {0, 1, 0, -0.25}});
  ASSERT_EQ(out.scene.parts.size(), 4u);
  expect_valid_parts(out);
}

TEST(PlaneFracture, CapsHaveTheInteriorMaterialFlatNormalsAndWorldScaleUvs) {
  FractureSettings settings;
  settings.interior_material_name = "stone";
  settings.interior_color = {0.1, 0.2, 0.3};
  settings.cap_uv_scale = 4;
  FractureOutput out = cut(cube_mesh({0, 0, 0}, {2, 2, 2}), {{0, 0, 1, -1}}, settings);
  ASSERT_EQ(out.scene.parts.size(), 2u);
  const PartsScene& scene = out.scene;
  ASSERT_EQ(scene.materials.size(), 2u);
  EXPECT_EQ(scene.interior_material, 1);
  EXPECT_EQ(scene.materials[1].name, "stone");
  EXPECT_EQ(scene.materials[1].base_color, (std::array<double, 4>{0.1, 0.2, 0.3, 1}));
  for (const Part& p : scene.parts) {
    double outward = p.centre_of_mass.z < 1 ? 1 : -1;  // the lower half's cap faces up
    double u_min = 1e9, u_max = -1e9;
    int caps = 0;
    for (std::size_t t = 0; t < p.mesh.triangles.size(); ++t) {
      if (p.mesh.triangle_material[t] != 1) continue;
      ++caps;
      for (int c = 0; c < 3; ++c) {
        EXPECT_EQ(p.mesh.corner_normals[3 * t + c], (Vec3{0, 0, outward}));
        u_min = std::min(u_min, p.mesh.corner_uvs[3 * t + c].x);
        u_max = std::max(u_max, p.mesh.corner_uvs[3 * t + c].x);
      }
    }
    EXPECT_GT(caps, 0);
    EXPECT_NEAR(cap_area(p, 1), 4, 1e-12);
    EXPECT_NEAR(u_max - u_min, 2 * 4, 1e-12);  // a 2-unit cap at 4 UV units per unit
  }
}

TEST(PlaneFracture, InterpolatesSurfaceAttributesAlongCutEdges) {
  Mesh cube = cube_mesh({0, 0, 0}, {1, 1, 1});
  for (std::size_t t = 0; t < cube.triangles.size(); ++t)
    for (std::uint32_t v : cube.triangles[t]) {
      cube.corner_uvs.push_back({cube.positions[v].z, 0});  // u = height
      cube.corner_normals.push_back({0, 0, 1});
    }
  FractureOutput out = cut(cube, {{0, 0, 1, -0.25}});
  for (const Part& p : out.scene.parts)
    for (std::size_t t = 0; t < p.mesh.triangles.size(); ++t) {
      if (p.mesh.triangle_material[t] != 0) continue;
      for (int c = 0; c < 3; ++c) {
        double z = p.mesh.positions[p.mesh.triangles[t][c]].z + p.centre_of_mass.z;
        EXPECT_NEAR(p.mesh.corner_uvs[3 * t + c].x, z, 1e-15);
      }
    }
}

// A prism over a self-crossing quadrilateral: a closed, consistently oriented
// surface that intersects itself, so its cross-section loop crosses itself.
Mesh bowtie_prism() {
  Mesh m;
  const Vec2 q[4] = {{0, 0}, {3, 1}, {3, 0}, {0, 2}};
  for (double z : {0.0, 1.0})
    for (const Vec2& p : q) m.positions.push_back({p.x, p.y, z});
  m.triangles = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}};  // bottom and top fans
  for (std::uint32_t i = 0; i < 4; ++i) {
    std::uint32_t j = (i + 1) % 4;
    m.triangles.push_back({i, j, j + 4});
    m.triangles.push_back({i, j + 4, i + 4});
  }
  m.triangle_material.assign(m.triangles.size(), 0);
  return m;
}

TEST(PlaneFracture, SelfIntersectingSolidStaysClosedAndConservesVolume) {
  Mesh prism = bowtie_prism();
  ASSERT_TRUE(IsClosedOriented(prism));
  FractureOutput out = cut(prism, {{0, 0, 1, -0.5}});
  ASSERT_EQ(out.scene.parts.size(), 2u);
  for (const Part& p : out.scene.parts) {
    EXPECT_TRUE(IsClosedOriented(p.mesh)) << p.name;
    EXPECT_TRUE(p.closed);
  }
  EXPECT_LE(out.volume_error, 1e-12);
  EXPECT_NEAR(out.scene.parts[0].volume, out.input.volume / 2, 1e-15);
  // The crossing at (2, 2/3) was added to the cap and to the walls beside it.
  ASSERT_FALSE(out.warnings.empty());
  EXPECT_NE(out.warnings.back().find("cut loops cross"), std::string::npos);
}

// Later planes crossing earlier caps leave seam points used only by two caps; they
// are taken out again, so no part keeps a vertex that only two caps share.
TEST(PlaneFracture, CapsDoNotKeepSeamOnlyVertices) {
  Mesh sphere = uv_sphere_mesh({}, 1.0, 24, 32);
  std::vector<Plane> planes;
  for (int i = 0; i < 12; ++i)
    planes.push_back({std::cos(0.7 * i), std::sin(1.3 * i), std::cos(2.1 * i), 0.2 * std::sin(3.7 * i)});
  FractureOutput out = cut(sphere, planes);
  ASSERT_GT(out.scene.parts.size(), 30u);
  expect_valid_parts(out);
  const std::uint32_t interior = static_cast<std::uint32_t>(out.scene.interior_material);
  std::size_t seam_only = 0, triangles = 0;
  for (const Part& p : out.scene.parts) {
    triangles += p.mesh.triangles.size();
    std::vector<std::vector<Vec3>> cap_normals(p.mesh.positions.size());
    std::vector<bool> on_surface(p.mesh.positions.size(), false);
    for (std::size_t t = 0; t < p.mesh.triangles.size(); ++t)
      for (int c = 0; c < 3; ++c) {
        std::uint32_t v = p.mesh.triangles[t][c];
        if (p.mesh.triangle_material[t] != interior) on_surface[v] = true;
        else if (std::find(cap_normals[v].begin(), cap_normals[v].end(), p.mesh.corner_normals[3 * t + c]) == cap_normals[v].end())
          cap_normals[v].push_back(p.mesh.corner_normals[3 * t + c]);
      }
    for (std::size_t v = 0; v < p.mesh.positions.size(); ++v) seam_only += !on_surface[v] && cap_normals[v].size() == 2;
  }
  EXPECT_EQ(seam_only, 0u);      // 21,006 without the clean-up
  EXPECT_LT(triangles, 15000u);  // 10,360 with it, 52,508 without
}

TEST(PlaneFracture, SeparateInputSolidsAreSeparateParts) {
  Mesh two = merged(cube_mesh({0, 0, 0}, {1, 1, 1}), cube_mesh({2, 0, 0}, {3, 1, 1}));
  EXPECT_EQ(cut(two, {}).scene.parts.size(), 2u);
  EXPECT_EQ(cut(two, {{0, 1, 0, -0.5}}).scene.parts.size(), 4u);
}

TEST(PlaneFracture, InsideOutInputIsReoriented) {
  Mesh cube = cube_mesh({0, 0, 0}, {1, 1, 1});
  for (auto& t : cube.triangles) std::swap(t[1], t[2]);
  FractureOutput out = cut(cube, {{1, 0, 0, -0.5}});
  EXPECT_EQ(out.input.reoriented_shells, 1u);
  EXPECT_NEAR(out.input.volume, 1.0, 1e-15);
  expect_valid_parts(out);
}

TEST(PlaneFracture, OpenBoxIsCutAsASurface) {
  Mesh box = cube_mesh({0, 0, 0}, {1, 1, 1});
  box.triangles.erase(box.triangles.begin() + 2, box.triangles.begin() + 4);  // no top
  box.triangle_material.resize(box.triangles.size());
  FractureOutput out = cut(box, {{0, 0, 1, -0.5}});
  EXPECT_FALSE(out.input.closed);
  EXPECT_EQ(out.input.open_boundary_edges, 4u);
  ASSERT_EQ(out.scene.parts.size(), 2u);
  // The cut loop around the walls closes, so both sides get a cap: the bottom is now a closed box.
  EXPECT_TRUE(out.scene.parts[0].closed);
  EXPECT_FALSE(out.scene.parts[1].closed);
  EXPECT_EQ(out.scene.parts[1].cap_count, 1);
  EXPECT_FALSE(out.warnings.empty());
}

TEST(PlaneFracture, OpenSheetChainsAreNotCapped) {
  Mesh sheet;
  sheet.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  sheet.triangles = {{0, 1, 2}, {0, 2, 3}};
  sheet.triangle_material = {0, 0};
  FractureOutput out = cut(sheet, {{1, 0, 0, -0.5}});
  EXPECT_EQ(out.scene.parts.size(), 2u);
  EXPECT_EQ(out.open_cut_chains, 1u);  // one chain, seen from both sides
  for (const Part& p : out.scene.parts) EXPECT_EQ(p.cap_count, 0);
}

TEST(PlaneFracture, Determinism) {
  Mesh sphere = uv_sphere_mesh({0.1, 0.2, 0.3}, 1.0, 20, 28);
  std::vector<Plane> planes{{1, 2, 3, -0.4}, {-3, 1, 0.5, 0.2}};
  FractureOutput a = cut(sphere, planes), b = cut(sphere, planes);
  ASSERT_EQ(a.scene.parts.size(), b.scene.parts.size());
  for (std::size_t i = 0; i < a.scene.parts.size(); ++i) {
    EXPECT_EQ(a.scene.parts[i].mesh.positions, b.scene.parts[i].mesh.positions);
    EXPECT_EQ(a.scene.parts[i].mesh.triangles, b.scene.parts[i].mesh.triangles);
  }
}

// The parts of two runs (one thread against `threads`) bit for bit.
void expect_same_parts(const FractureOutput& a, const FractureOutput& b, unsigned threads) {
  ASSERT_EQ(a.scene.parts.size(), b.scene.parts.size()) << threads << " threads";
  for (std::size_t i = 0; i < a.scene.parts.size(); ++i) {
    const Part &p = a.scene.parts[i], &q = b.scene.parts[i];
    EXPECT_EQ(p.centre_of_mass, q.centre_of_mass) << threads << " threads, part " << i;
    EXPECT_EQ(p.mesh.positions, q.mesh.positions);
    EXPECT_EQ(p.mesh.triangles, q.mesh.triangles);
    EXPECT_EQ(p.mesh.corner_normals, q.mesh.corner_normals);
    EXPECT_EQ(p.mesh.corner_uvs, q.mesh.corner_uvs);
    EXPECT_EQ(p.inertia, q.inertia);
    EXPECT_EQ(p.area, q.area);
  }
}

// Meshes past the block sizes (65,536 faces or vertices) take the parallel passes:
// blocked input topology, partitioned weld, blocked sums, and the first cut made
// beside the topology pass, which is kept only when the input is one solid that is
// the welded mesh unchanged. Two solids and an inside-out sphere make it drop that
// cut; all three must give one thread's bits for any thread count.
TEST(PlaneFracture, LargeMeshesGiveTheSameBitsForAnyThreadCount) {
  const Mesh sphere = uv_sphere_mesh({0.1, 0.2, 0.3}, 1.0, 300, 440);
  ASSERT_GT(sphere.triangles.size(), 2u * 65536u);
  Mesh inside_out = sphere;
  for (auto& t : inside_out.triangles) std::swap(t[1], t[2]);
  const Mesh two = merged(sphere, transformed(sphere, 0.5, {3, 0, 0}));
  const std::vector<Plane> planes{{1, 2, 3, -0.4}, {0, 1, 0, 0.1}};
  for (const Mesh* mesh : std::initializer_list<const Mesh*>{&sphere, &two, &inside_out}) {
    FractureSettings one;
    one.threads = 1;
    const FractureOutput a = cut(*mesh, planes, one);
    ASSERT_GE(a.scene.parts.size(), 4u);
    for (unsigned threads : {2u, 3u}) {
      FractureSettings many;
      many.threads = threads;
      const FractureOutput b = cut(*mesh, planes, many);
      expect_same_parts(a, b, threads);
      EXPECT_EQ(a.input.area, b.input.area);
      EXPECT_EQ(a.input.volume, b.input.volume);
      EXPECT_EQ(a.input.bbox_min, b.input.bbox_min);
      EXPECT_EQ(a.input.welded_vertices, b.input.welded_vertices);
      EXPECT_EQ(a.warnings, b.warnings);
    }
  }
}

TEST(PlaneFracture, SameBitsForAnyThreadCount) {
  // Large enough that both sides of a cut are split as jobs of their own, and cut into
  // enough parts that a plane's parts are cut in parallel.
  Mesh sphere = uv_sphere_mesh({0.1, 0.2, 0.3}, 1.0, 120, 160);
  std::vector<Plane> planes{{1, 2, 3, -0.4}, {-3, 1, 0.5, 0.2}, {0, 1, 0, 0.1}, {1, -1, 0.2, 0.3}};
  ASSERT_GT(sphere.triangles.size(), 20000u);
  FractureSettings one;
  one.threads = 1;
  const FractureOutput a = cut(sphere, planes, one);
  ASSERT_GE(a.scene.parts.size(), 8u);
  for (unsigned threads : {2u, 3u, 8u}) {
    FractureSettings many;
    many.threads = threads;
    const FractureOutput b = cut(sphere, planes, many);
    expect_same_parts(a, b, threads);
    EXPECT_EQ(a.warnings, b.warnings);
  }
}

TEST(PlaneFractureErrors, RejectsBadInput) {
  auto error_of = [](Model model, std::vector<Plane> planes) {
    FractureSettings s;
    s.planes = std::move(planes);
    Result<fracture::FractureOutput> out = fracture::fracture_model(model, s);
    EXPECT_FALSE(out.ok());
    return out.ok() ? std::string() : out.error().message;
  };
  Model cube = as_model(cube_mesh({0, 0, 0}, {1, 1, 1}));
  EXPECT_EQ(error_of(cube, {{0, 0, 0, 1}}), "plane 1 (0,0,0,1): A, B and C are all zero");
  EXPECT_EQ(error_of(as_model(Mesh{}), {}), "the mesh has no faces");
  Model nan = cube;
  nan.mesh.positions[3].y = std::nan("");
  EXPECT_EQ(error_of(nan, {}), "vertex 3 has a non-finite coordinate (NaN or Inf)");
  // Finite but huge: products in CGAL's predicates and the mass properties would
  // overflow (the tester's SIGSEGV in triangulate_cap came from 9e18).
  Model huge = cube;
  huge.mesh.positions[2].z = 9e18;
  EXPECT_EQ(error_of(huge, {{0, 0, 1, -0.5}}), "vertex 2 has a coordinate beyond 1e18");
  EXPECT_EQ(error_of(cube, {{0, 0, 1, -1e300}}), "plane 1 (0,0,1,-1.0000000000000001e+300) has a coefficient beyond 1e18");
  Model uv = cube;
  uv.mesh.corner_uvs.assign(3 * uv.mesh.triangles.size(), Vec2{});
  uv.mesh.corner_uvs[4].y = INFINITY;
  EXPECT_EQ(error_of(uv, {}), "triangle 1 corner 1: texture coordinate is NaN, infinite or beyond the float range");
  Model degenerate = as_model(Mesh{{{0, 0, 0}, {0, 0, 0}, {0, 0, 0}}, {{0, 1, 2}}, {0}, {}, {}});
  EXPECT_EQ(error_of(degenerate, {}), "the mesh has no faces left after dropping degenerate triangles");
}

}  // namespace
}  // namespace shardkit::test
