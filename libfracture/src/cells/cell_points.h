// Double positions of named points. Each is computed from its name alone, so every
// cell that uses a point gets the same bits.
#pragma once

#include <utility>
#include <vector>

#include "point_key.h"
#include "voronoi_complex.h"
#include "work_mesh.h"

namespace shardkit::fracture::detail {

class PointPositions {
 public:
  // triangle_points: every triangle point in use (any order, repeats allowed). Their
  // positions are the exact intersections, rounded once (computed here, in parallel).
  PointPositions(const VoronoiComplex& complex, const WorkMesh& mesh, std::vector<PointKey> triangle_points,
                 const Parallel& parallel);

  Vec3 position(const PointKey& key) const;
  void add_cap_extra(const PointKey& key, const Vec3& p);  // before any cell reads it
  const std::vector<std::pair<PointKey, Vec3>>& triangle_points() const { return triangle_points_; }

 private:
  Vec3 edge_point(const PointKey& key) const;
  const VoronoiComplex& vc_;
  const WorkMesh& mesh_;
  std::vector<std::pair<PointKey, Vec3>> triangle_points_;  // sorted by key
  std::vector<std::pair<PointKey, Vec3>> extras_;           // sorted by key
};

}  // namespace shardkit::fracture::detail
