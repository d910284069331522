// Static colliders: what Bounce domains and scenery meshes become with contacts on.
#include <algorithm>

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

}  // namespace

void ContactWorld::add_plane(Vec3 point, Vec3 normal) {
  const btVector3 n = bt(normal).normalized();
  impl_->add_static(std::make_unique<btStaticPlaneShape>(n, n.dot(bt(point))), btTransform::getIdentity());
}

void ContactWorld::add_box(Vec3 lo, Vec3 hi) {
  const btVector3 half = (bt(hi) - bt(lo)) * 0.5;
  auto box = std::make_unique<btBoxShape>(half);
  box->setMargin(margin_for(half[half.minAxis()]));
  btTransform where = btTransform::getIdentity();
  where.setOrigin((bt(hi) + bt(lo)) * 0.5);
  impl_->add_static(std::move(box), where);
}

void ContactWorld::add_sphere(Vec3 centre, double radius) {
  btTransform where = btTransform::getIdentity();
  where.setOrigin(bt(centre));
  impl_->add_static(std::make_unique<btSphereShape>(radius), where);
}

void ContactWorld::add_cylinder(Vec3 base, Vec3 axis, double radius) {
  const double half_height = 0.5 * length(axis);
  auto cylinder = std::make_unique<btCylinderShape>(btVector3(radius, half_height, radius));
  cylinder->setMargin(margin_for(std::min(radius, half_height)));
  impl_->add_static(std::move(cylinder), btTransform(y_onto(bt(axis)), bt(base + axis * 0.5)));
}

void ContactWorld::add_cone(Vec3 apex, Vec3 axis, double radius) {
  // Bullet's cone has its apex up (+y) and its centre halfway along the height.
  const double height = length(axis);
  auto cone = std::make_unique<btConeShape>(radius, height);
  cone->setMargin(margin_for(std::min(radius, height)) * 0.1);  // a cone's margin is added outside it
  impl_->add_static(std::move(cone), btTransform(y_onto(bt(axis * -1.0)), bt(apex + axis * 0.5)));
}

void ContactWorld::add_triangles(const std::vector<Vec3>& positions,
                                 const std::vector<std::array<std::uint32_t, 3>>& triangles) {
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
  auto shape = std::make_unique<btBvhTriangleMeshShape>(mesh.get(), true);
  m.static_meshes.push_back(std::move(mesh));
  m.add_static(std::move(shape), btTransform::getIdentity());
}

}  // namespace shardkit::sim::detail
