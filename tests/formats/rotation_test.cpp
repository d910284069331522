// shardkit/rotation.h: the conventions its header promises (Hamilton order,
// column-major Mat4, glTF's slerp) and that its twin variants agree up to rounding.
#include "shardkit/rotation.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace shardkit {
namespace {

constexpr double kPi = std::numbers::pi;

// The rotation by `angle` about the unit `axis`.
Quat about(Vec3 axis, double angle) {
  const double s = std::sin(angle / 2);
  return {axis.x * s, axis.y * s, axis.z * s, std::cos(angle / 2)};
}

void expect_near(Vec3 a, Vec3 b, double tolerance = 1e-15) {
  EXPECT_NEAR(a.x, b.x, tolerance);
  EXPECT_NEAR(a.y, b.y, tolerance);
  EXPECT_NEAR(a.z, b.z, tolerance);
}

void expect_same_rotation(const Quat& a, const Quat& b, double tolerance = 1e-15) {
  EXPECT_NEAR(std::abs(dot(a, b)), 1, tolerance);
}

TEST(Rotation, BothRotatesTurnAQuarterAboutZ) {
  const Quat q = about({0, 0, 1}, kPi / 2);
  expect_near(rotate_by_matrix(q, {1, 0, 0}), {0, 1, 0});
  expect_near(rotate_by_sandwich(q, {1, 0, 0}), {0, 1, 0});
  expect_near(rotate_by_matrix(q, {0, 0, 2}), {0, 0, 2});
}

TEST(Rotation, MatrixAndSandwichAgreeUpToRounding) {
  const Quat q = normalized(Quat{0.3, -0.5, 0.7, 0.4});
  for (const Vec3 v : {Vec3{1, 2, 3}, Vec3{-4, 0.5, 0}, Vec3{0, 0, -1}})
    expect_near(rotate_by_matrix(q, v), rotate_by_sandwich(q, v), 1e-14);
}

TEST(Rotation, HamiltonProductAppliesTheRightFactorFirst) {
  const Quat x = about({1, 0, 0}, kPi / 2), z = about({0, 0, 1}, kPi / 2);
  const Vec3 v{0, 1, 0};
  // z * x: first x (y -> z), then z (z stays).
  expect_near(rotate_by_matrix(z * x, v), rotate_by_matrix(z, rotate_by_matrix(x, v)));
  expect_near(rotate_by_matrix(z * x, v), {0, 0, 1});
  EXPECT_EQ(Quat{} * z, z);
}

TEST(Rotation, SlerpsKeepTheEndpointsAndHalveTheAngle) {
  const Quat a = about({0, 1, 0}, 0.2), b = about({0, 1, 0}, 1.4), mid = about({0, 1, 0}, 0.8);
  for (auto slerp : {slerp_atan2, slerp_acos}) {
    expect_same_rotation(slerp(a, b, 0), a);
    expect_same_rotation(slerp(a, b, 1), b);
    expect_same_rotation(slerp(a, b, 0.5), mid);
    EXPECT_NEAR(rotation_angle(slerp(a, b, 0.25), a), 0.3, 1e-14);
  }
  EXPECT_EQ(slerp_acos(a, b, 0), a);  // keys come back unchanged
}

TEST(Rotation, SlerpsTakeTheShorterArc) {
  const Quat a = about({0, 0, 1}, 0.1), b = -about({0, 0, 1}, 0.5);  // -q: the same rotation
  expect_same_rotation(slerp_atan2(a, b, 0.5), about({0, 0, 1}, 0.3));
  expect_same_rotation(slerp_acos(a, b, 0.5), about({0, 0, 1}, 0.3));
  expect_same_rotation(nlerp(a, b, 0), a);
}

TEST(Rotation, RotationAngleIgnoresTheQuaternionsSign) {
  const Quat a = about({1, 0, 0}, 0.25);
  EXPECT_NEAR(rotation_angle(a, about({1, 0, 0}, 1)), 0.75, 1e-15);
  EXPECT_NEAR(rotation_angle(a, -about({1, 0, 0}, 1)), 0.75, 1e-15);
  EXPECT_EQ(rotation_angle(a, a), 0);
}

TEST(Rotation, NormalizedDividesAndMakesZeroTheIdentity) {
  EXPECT_EQ(normalized(Quat{0, 0, 0, 2}), Quat{});
  EXPECT_EQ(normalized(Quat{0, 0, 0, 0}), Quat{});
  EXPECT_NEAR(norm(normalized(Quat{1, 2, 3, 4})), 1, 1e-15);
}

TEST(Rotation, RigidTransformIsColumnMajorAndMatchesRotate) {
  const Quat q = normalized(Quat{0.1, 0.2, -0.3, 0.9});
  const Vec3 t{5, -6, 7}, p{1, -2, 0.5};
  const Mat4 m = rigid_transform(t, q);
  EXPECT_EQ((Vec3{m[12], m[13], m[14]}), t);  // translation in the last column
  EXPECT_EQ(m[15], 1);
  expect_near(transform_point(m, p), t + rotate_by_sandwich(q, p), 1e-14);
  // Its 3x3 is the rotation matrix, transposed into column-major.
  const Mat3 r = rotation_matrix(q);
  for (int row = 0; row < 3; ++row)
    for (int col = 0; col < 3; ++col) EXPECT_NEAR(m[col * 4 + row], r[row * 3 + col], 1e-15);
}

TEST(Rotation, RotationOfInvertsRigidTransformAndDropsScale) {
  const Quat q = normalized(Quat{-0.4, 0.2, 0.1, -0.8});
  Mat4 m = rigid_transform({1, 2, 3}, q);
  for (int i = 0; i < 4; ++i) m[4 + i] *= 3;  // scale the y column
  const Quat back = rotation_of(m);
  expect_same_rotation(back, q, 1e-14);
  EXPECT_GE(back.w, 0);  // the one of q, -q with w >= 0
  EXPECT_EQ(rotation_of(identity_mat4()), Quat{});
}

TEST(Rotation, ProductWithIdentityAndOfTwoRotations) {
  const Mat4 m = rigid_transform({1, 2, 3}, normalized(Quat{0.5, 0.1, 0.2, 0.7}));
  EXPECT_EQ(multiply(m, identity_mat4()), m);
  EXPECT_EQ(multiply(identity_mat4(), m), m);
  // Two quarter turns about z are a half turn: x -> -x, y -> -y.
  const Mat4 quarter = rigid_transform({}, about({0, 0, 1}, kPi / 2));
  const Mat4 half = multiply(quarter, quarter);
  expect_near(transform_point(half, {1, 0, 0}), {-1, 0, 0});
  expect_near(transform_point(half, {0, 1, 0}), {0, -1, 0});
  // The right factor applies first: translate then turn moves the point off the axis.
  const Mat4 shift = rigid_transform({1, 0, 0}, Quat{});
  expect_near(transform_point(multiply(quarter, shift), {0, 0, 0}), {0, 1, 0});
  expect_near(transform_point(multiply(shift, quarter), {0, 0, 0}), {1, 0, 0});
}

}  // namespace
}  // namespace shardkit
