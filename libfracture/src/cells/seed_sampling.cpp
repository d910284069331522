#include "seed_sampling.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>

namespace shardkit::fracture::detail {
namespace {

using IK = CGAL::Exact_predicates_inexact_constructions_kernel;
using SurfaceMesh = CGAL::Surface_mesh<IK::Point_3>;

constexpr double kImpactShare = 0.75;  // seeds in the impact sphere
constexpr std::size_t kTriesPerSeed = 10000;

// SplitMix64's finaliser (Steele, Lea, Flood 2014), the same mix as libsim's streams.
constexpr std::uint64_t mix64(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// Draw d of try k: uniform in [0, 1).
double uniform(std::uint64_t seed, std::uint64_t k, std::uint64_t d) {
  return static_cast<double>(mix64(mix64(mix64(seed) ^ k) ^ d) >> 11) * 0x1.0p-53;
}

class InsideTest {
 public:
  explicit InsideTest(const WorkMesh& mesh) {
    std::vector<SurfaceMesh::Vertex_index> v;
    for (const Vec3& p : mesh.positions) v.push_back(surface_.add_vertex({p.x, p.y, p.z}));
    for (const Triangle& t : mesh.triangles) surface_.add_face(v[t[0]], v[t[1]], v[t[2]]);
    side_ = std::make_unique<CGAL::Side_of_triangle_mesh<SurfaceMesh, IK>>(surface_);
  }
  bool inside(const Vec3& p) const { return (*side_)(IK::Point_3(p.x, p.y, p.z)) == CGAL::ON_BOUNDED_SIDE; }

 private:
  SurfaceMesh surface_;
  std::unique_ptr<CGAL::Side_of_triangle_mesh<SurfaceMesh, IK>> side_;
};

void bounds(const WorkMesh& mesh, Vec3& lo, Vec3& hi) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  lo = {inf, inf, inf};
  hi = {-inf, -inf, -inf};
  for (const Vec3& p : mesh.positions)
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], p[k]), hi[k] = std::max(hi[k], p[k]);
}

}  // namespace

std::vector<std::uint8_t> points_inside(const WorkMesh& mesh, const std::vector<Vec3>& points) {
  InsideTest test(mesh);
  std::vector<std::uint8_t> inside;
  for (const Vec3& p : points) inside.push_back(test.inside(p));
  return inside;
}

SeedSample sample_seeds(const WorkMesh& mesh, bool closed, std::size_t count, std::uint64_t seed,
                        const std::optional<ImpactCluster>& impact) {
  SeedSample out;
  Vec3 lo, hi;
  bounds(mesh, lo, hi);
  std::optional<InsideTest> test;
  if (closed) test.emplace(mesh);
  std::uint64_t k = 0;
  for (std::size_t s = 0; s < count; ++s) {
    // Seed s is near the impact when its own draw says so, whatever came before.
    const bool near = impact && uniform(seed, s, 0xfeed) < kImpactShare;
    bool found = false;
    for (std::size_t tries = 0; tries < kTriesPerSeed && !found; ++tries, ++k) {
      Vec3 p;
      if (near) {
        Vec3 d{2 * uniform(seed, k, 0) - 1, 2 * uniform(seed, k, 1) - 1, 2 * uniform(seed, k, 2) - 1};
        if (dot(d, d) > 1) continue;
        p = impact->centre + d * impact->radius;
      } else {
        p = {lo.x + (hi.x - lo.x) * uniform(seed, k, 0), lo.y + (hi.y - lo.y) * uniform(seed, k, 1),
             lo.z + (hi.z - lo.z) * uniform(seed, k, 2)};
      }
      found = !test || test->inside(p);
      if (found) out.seeds.push_back(p);
    }
    if (!found) {
      out.error = near ? "the impact sphere holds none of the mesh's volume"
                       : "no point inside the mesh was found in " + std::to_string(kTriesPerSeed) + " tries";
      return out;
    }
  }
  return out;
}

}  // namespace shardkit::fracture::detail
