#include "contacts/convex_parts.h"

#include <hacdHACD.h>
#include <LinearMath/btConvexHullComputer.h>

#include <algorithm>
#include <cmath>

namespace shardkit::sim::detail {

double hull_volume(const std::vector<Vec3>& points) {
  if (points.size() < 4) return 0;
  std::vector<double> coords;
  for (const Vec3& p : points) coords.insert(coords.end(), {p.x, p.y, p.z});
  btConvexHullComputer hull;
  hull.compute(coords.data(), 3 * sizeof(double), static_cast<int>(points.size()), 0, 0);
  // Tetrahedra from the first vertex to every face's fan.
  const btVector3 origin = hull.vertices.size() ? hull.vertices[0] : btVector3(0, 0, 0);
  double six_volume = 0;
  for (int f = 0; f < hull.faces.size(); ++f) {
    const btConvexHullComputer::Edge* first = &hull.edges[hull.faces[f]];
    const btVector3 a = hull.vertices[first->getSourceVertex()];
    const btConvexHullComputer::Edge* e = first->getNextEdgeOfFace();
    for (; e->getTargetVertex() != first->getSourceVertex(); e = e->getNextEdgeOfFace()) {
      const btVector3 b = hull.vertices[e->getSourceVertex()], c = hull.vertices[e->getTargetVertex()];
      six_volume += (a - origin).dot((b - origin).cross(c - origin));
    }
  }
  return std::abs(six_volume) / 6;
}

ConvexParts convex_parts(const Mesh& mesh, double volume, const std::vector<Vec3>& hull) {
  if (!(volume > 0) || mesh.triangles.size() < 8) return {};
  if (hull_volume(hull) <= (1 + kConvexSlack) * volume) return {};
  std::vector<HACD::Vec3<HACD::Real>> points;
  points.reserve(mesh.positions.size());
  for (const Vec3& p : mesh.positions) points.emplace_back(p.x, p.y, p.z);
  std::vector<HACD::Vec3<long>> triangles;
  triangles.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) triangles.emplace_back(long(t[0]), long(t[1]), long(t[2]));
  HACD::HACD hacd;
  hacd.SetPoints(points.data());
  hacd.SetNPoints(points.size());
  hacd.SetTriangles(triangles.data());
  hacd.SetNTriangles(triangles.size());
  // HACD scales the mesh to this size and measures concavity in those units: parts
  // stay within 2% of the piece's size of the surface they stand for.
  hacd.SetScaleFactor(1000);
  hacd.SetConcavity(20);
  hacd.SetNClusters(2);
  hacd.SetNVerticesPerCH(64);
  hacd.SetCompacityWeight(0.1);
  hacd.SetVolumeWeight(0);
  // Without the extra points, concavity is measured at vertices only and a flat face
  // of the U merges with anything (its parts came out as slivers of 3 points).
  hacd.SetAddExtraDistPoints(true);
  hacd.SetAddNeighboursDistPoints(true);
  hacd.SetAddFacesPoints(true);
  if (!hacd.Compute() || hacd.GetNClusters() < 2) return {};
  ConvexParts parts;
  for (std::size_t k = 0; k < hacd.GetNClusters(); ++k) {
    std::vector<HACD::Vec3<HACD::Real>> ch_points(hacd.GetNPointsCH(k));
    std::vector<HACD::Vec3<long>> ch_triangles(hacd.GetNTrianglesCH(k));
    if (ch_points.size() < 4 || !hacd.GetCH(k, ch_points.data(), ch_triangles.data())) continue;
    auto& part = parts.emplace_back();
    for (const auto& p : ch_points) part.push_back({p.X(), p.Y(), p.Z()});
  }
  if (parts.size() < 2) return {};
  return parts;
}

}  // namespace shardkit::sim::detail
