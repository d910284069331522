// Static colliders: what Bounce domains and scenery meshes become with contacts on.
#include <algorithm>

#include <BulletCollision/CollisionDispatch/btInternalEdgeUtility.h>

#include "contacts/world_impl.h"

namespace shardkit::sim::detail {
namespace {

// Bullet's round shapes stand along their local y axis; this turns y onto `axis`.
btQuaternion y_onto(const btVector3& axis) {
  const btVector3 y(0, 1, 0), a = axis.normalized();
  const double c = y.dot(a);
  if (c < -1 + 1e-12) return btQuaternion(btVector3(1, 0, 0), SIMD_PI);
  return shortestArcQuat(y, a);
}

// A collision margin well inside the shape's smallest dimension: Bullet's default
// (0.04 units) is larger than a thin wall or a small ball.
double margin_for(double smallest) { return std::min(0.04, 0.1 * smallest); }

// Bullet calls this for each new contact with an object flagged for it (scenery
// meshes): a piece sliding over a mesh meets the edges between its triangles, whose
// normals would kick it sideways; this turns them to the faces' (Bullet's
// btInternalEdgeUtility, with the edge data made in add_triangles).
bool smooth_internal_edges(btManifoldPoint& point, const btCollisionObjectWrapper* a, int part_a, int index_a,
                           const btCollisionObjectWrapper* b, int part_b, int index_b) {
  btAdjustInternalEdgeContacts(point, b, a, part_b, index_b);
  btAdjustInternalEdgeContacts(point, a, b, part_a, index_a);
  return true;
}

}  // namespace

void ContactWorld::add_plane(Vec3 point, Vec3 normal, Surface surface) {
  const btVector3 n = bt(normal).normalized();
  impl_->add_static(std::make_unique<RelativeBreaking<btStaticPlaneShape>>(n, n.dot(bt(point))), btTransform::getIdentity(), surface);
}

void ContactWorld::add_box(Vec3 lo, Vec3 hi, Surface surface) {
  const btVector3 half = (bt(hi) - bt(lo)) * 0.5;
  auto box = std::make_unique<RelativeBreaking<btBoxShape>>(half);
  box->setMargin(margin_for(half[half.minAxis()]));
  btTransform where = btTransform::getIdentity();
  where.setOrigin((bt(hi) + bt(lo)) * 0.5);
  impl_->add_static(std::move(box), where, surface);
}

void ContactWorld::add_sphere(Vec3 centre, double radius, Surface surface) {
  btTransform where = btTransform::getIdentity();
  where.setOrigin(bt(centre));
  impl_->add_static(std::make_unique<RelativeBreaking<btSphereShape>>(radius), where, surface);
}

void ContactWorld::add_cylinder(Vec3 base, Vec3 axis, double radius, Surface surface) {
  const double half_height = 0.5 * length(axis);
  auto cylinder = std::make_unique<RelativeBreaking<btCylinderShape>>(btVector3(radius, half_height, radius));
  cylinder->setMargin(margin_for(std::min(radius, half_height)));
  impl_->add_static(std::move(cylinder), btTransform(y_onto(bt(axis)), bt(base + axis * 0.5)), surface);
}

void ContactWorld::add_cone(Vec3 apex, Vec3 axis, double radius, Surface surface) {
  // Bullet's cone has its apex up (+y) and its centre halfway along the height.
  const double height = length(axis);
  auto cone = std::make_unique<RelativeBreaking<btConeShape>>(radius, height);
  cone->setMargin(margin_for(std::min(radius, height)) * 0.1);  // a cone's margin is added outside it
  impl_->add_static(std::move(cone), btTransform(y_onto(bt(axis * -1.0)), bt(apex + axis * 0.5)), surface);
}

void ContactWorld::add_triangles(const std::vector<Vec3>& positions,
                                 const std::vector<std::array<std::uint32_t, 3>>& triangles, Surface surface,
                                 bool smooth_edges) {
  if (triangles.empty()) return;
  Impl& m = *impl_;
  // Bullet reads the arrays where they are, so they live as long as the world.
  std::vector<btScalar>& vertices = m.static_vertices.emplace_back();
  for (const Vec3& p : positions) vertices.insert(vertices.end(), {p.x, p.y, p.z});
  std::vector<int>& indices = m.static_indices.emplace_back();
  for (const auto& t : triangles) indices.insert(indices.end(), {int(t[0]), int(t[1]), int(t[2])});
  auto mesh = std::make_unique<btTriangleIndexVertexArray>(
      static_cast<int>(triangles.size()), indices.data(), static_cast<int>(3 * sizeof(int)),
      static_cast<int>(positions.size()), vertices.data(), static_cast<int>(3 * sizeof(btScalar)));
  auto shape = std::make_unique<RelativeBreaking<btBvhTriangleMeshShape>>(mesh.get(), true);
  btBvhTriangleMeshShape* raw = shape.get();
  m.static_meshes.push_back(std::move(mesh));
  m.add_static(std::move(shape), btTransform::getIdentity(), surface);
  if (!smooth_edges) return;
  auto edges = std::make_unique<btTriangleInfoMap>();
  btGenerateInternalEdgeInfo(raw, edges.get());
  m.edge_maps.push_back(std::move(edges));
  btCollisionObject& object = *m.statics.back();
  object.setCollisionFlags(object.getCollisionFlags() | btCollisionObject::CF_CUSTOM_MATERIAL_CALLBACK);
  // One process-wide hook in Bullet; every world sets the same function.
  gContactAddedCallback = smooth_internal_edges;
}

}  // namespace shardkit::sim::detail
