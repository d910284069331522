#include "seed_sampling.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>

#include "shardkit/mix64.h"

namespace shardkit::fracture::detail {
namespace {

using IK = CGAL::Exact_predicates_inexact_constructions_kernel;
using SurfaceMesh = CGAL::Surface_mesh<IK::Point_3>;

constexpr double kImpactShare = 0.75;  // seeds in the impact sphere
constexpr std::size_t kTriesPerSeed = 10000;

// Draw d of try k: uniform in [0, 1).
double uniform(std::uint64_t seed, std::uint64_t k, std::uint64_t d) {
  return unit_interval_of(mix64(mix64(mix64(seed) ^ k) ^ d));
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

double enclosed_volume(const WorkMesh& mesh) {
  double v = 0;
  for (const Triangle& t : mesh.triangles)
    v += dot(mesh.positions[t[0]], cross(mesh.positions[t[1]], mesh.positions[t[2]])) / 6;
  return v;
}

// The solids with their boxes and point-in-solid tests (built on first use).
class SolidSet {
 public:
  explicit SolidSet(const std::vector<WorkMesh>& solids) : solids_(solids), tests_(solids.size()) {
    for (const WorkMesh& m : solids) {
      Vec3 lo, hi;
      bounds(m, lo, hi);
      lo_.push_back(lo);
      hi_.push_back(hi);
      volume_.push_back(std::max(0.0, enclosed_volume(m)));
    }
  }
  std::size_t size() const { return solids_.size(); }
  const Vec3& lo(std::size_t s) const { return lo_[s]; }
  const Vec3& hi(std::size_t s) const { return hi_[s]; }
  double volume(std::size_t s) const { return volume_[s]; }
  bool inside(std::size_t s, const Vec3& p) {
    for (int k = 0; k < 3; ++k)
      if (p[k] < lo_[s][k] || p[k] > hi_[s][k]) return false;
    if (!tests_[s]) tests_[s] = std::make_unique<InsideTest>(solids_[s]);
    return tests_[s]->inside(p);
  }
  bool inside_any(const Vec3& p) {
    for (std::size_t s = 0; s < size(); ++s)
      if (inside(s, p)) return true;
    return false;
  }

 private:
  const std::vector<WorkMesh>& solids_;
  std::vector<std::unique_ptr<InsideTest>> tests_;
  std::vector<Vec3> lo_, hi_;
  std::vector<double> volume_;
};

// The solid whose share of the total volume holds u (in [0, 1)).
std::size_t pick_solid(const SolidSet& solids, double u) {
  double total = 0;
  for (std::size_t s = 0; s < solids.size(); ++s) total += solids.volume(s);
  double at = u * total;
  for (std::size_t s = 0; s < solids.size(); ++s) {
    if (at < solids.volume(s)) return s;
    at -= solids.volume(s);
  }
  return solids.size() - 1;
}

}  // namespace

SeedSample sample_seeds(const std::vector<WorkMesh>& meshes, bool closed, std::size_t count, std::uint64_t seed,
                        const std::optional<ImpactCluster>& impact) {
  SeedSample out;
  SolidSet solids(meshes);
  Vec3 lo = solids.lo(0), hi = solids.hi(0);
  for (std::size_t s = 1; s < solids.size(); ++s)
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], solids.lo(s)[k]), hi[k] = std::max(hi[k], solids.hi(s)[k]);
  std::uint64_t k = 0;
  for (std::size_t s = 0; s < count; ++s) {
    // Seed s is near the impact when its own draw says so, whatever came before.
    const bool near = impact && uniform(seed, s, 0xfeed) < kImpactShare;
    bool found = false;
    for (std::size_t tries = 0; tries < kTriesPerSeed && !found; ++tries, ++k) {
      Vec3 p;
      std::size_t solid = 0;
      Vec3 a = lo, b = hi;
      if (!near && closed) {
        solid = pick_solid(solids, uniform(seed, k, 3));
        a = solids.lo(solid);
        b = solids.hi(solid);
      }
      if (near) {
        Vec3 d{2 * uniform(seed, k, 0) - 1, 2 * uniform(seed, k, 1) - 1, 2 * uniform(seed, k, 2) - 1};
        if (dot(d, d) > 1) continue;
        p = impact->centre + d * impact->radius;
      } else {
        p = {a.x + (b.x - a.x) * uniform(seed, k, 0), a.y + (b.y - a.y) * uniform(seed, k, 1),
             a.z + (b.z - a.z) * uniform(seed, k, 2)};
      }
      found = !closed || (near ? solids.inside_any(p) : solids.inside(solid, p));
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
