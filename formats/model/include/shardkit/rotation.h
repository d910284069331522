// The small rotation math every part shares, written once: quaternion arithmetic and
// interpolation, quaternions to and from matrices, and the 4x4 product.
//
// Conventions:
// - Quat is (x, y, z, w), glTF's order; a unit quaternion is a rotation, and q and -q
//   are the same one.
// - a * b is the Hamilton product: the rotation b first, then a.
// - Mat3 is row-major, Mat4 column-major as glTF (vec.h). Vectors are columns, so
//   multiply(a, b) applied to a point is a applied after b.
//
// Output bytes (tests/digests, the goldens) depend on the exact expressions here:
// -ffp-contract=off keeps each one as written, so do not reorder the arithmetic.
// Where the copies this replaced rounded differently, both ways stay, named for how
// they compute (rotate_by_matrix / rotate_by_sandwich, slerp_atan2 / slerp_acos).
#pragma once

#include <algorithm>
#include <cmath>

#include "shardkit/vec.h"

namespace shardkit {

// ---------------------------------------------------------------------------------------
// Quaternions as 4D vectors.

inline Quat operator+(const Quat& a, const Quat& b) { return {a.x + b.x, a.y + b.y, a.z + b.z, a.w + b.w}; }
inline Quat operator-(const Quat& a, const Quat& b) { return {a.x - b.x, a.y - b.y, a.z - b.z, a.w - b.w}; }
inline Quat operator-(const Quat& q) { return {-q.x, -q.y, -q.z, -q.w}; }
inline Quat operator*(const Quat& q, double s) { return {q.x * s, q.y * s, q.z * s, q.w * s}; }
inline Quat operator/(const Quat& q, double s) { return {q.x / s, q.y / s, q.z / s, q.w / s}; }
inline double dot(const Quat& a, const Quat& b) { return a.x * b.x + a.y * b.y + a.z * b.z + a.w * b.w; }
inline double norm(const Quat& q) { return std::sqrt(dot(q, q)); }

// Divides by the norm; a zero quaternion becomes the identity.
inline Quat normalized(const Quat& q) {
  const double n = norm(q);
  return n > 0 ? q / n : Quat{};
}

// The Hamilton product a * b: rotating by it is rotating by b, then by a.
inline Quat operator*(const Quat& a, const Quat& b) {
  return {a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y, a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
          a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w, a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z};
}

// ---------------------------------------------------------------------------------------
// Angles and interpolation (glTF's LINEAR rotation is slerp along the shorter arc).

// The angle between two unit quaternions seen as 4D vectors, accurate near 0 too
// (acos of a dot product near 1 loses half the digits).
inline double vector_angle(const Quat& a, const Quat& b) { return 2 * std::atan2(norm(a - b), norm(a + b)); }

// The rotation angle between two unit quaternions: 4 * atan2(|a - b|, |a + b|) with b
// on a's side of the 4D sphere, since q and -q are the same rotation.
inline double rotation_angle(const Quat& a, Quat b) {
  if (dot(a, b) < 0) b = -b;
  return 2 * vector_angle(a, b);
}

// Two slerps, because the copies they replace round differently and both reach output
// bytes: slerp_atan2 decides which keys simulate's glTF writer keeps, slerp_acos
// resamples the animation render draws. They agree to about 1e-16, not bit for bit, so
// making either one the other would change simulate's or render's output.

// Slerp with the angle from vector_angle (atan2), componentwise below sin 1e-9, and
// normalised by multiplying with 1 / norm.
inline Quat slerp_atan2(const Quat& a, Quat b, double s) {
  if (dot(a, b) < 0) b = -b;
  const double theta = vector_angle(a, b);
  const double sin_theta = std::sin(theta);
  const Quat r = sin_theta < 1e-9 ? a * (1 - s) + b * s
                                  : a * (std::sin((1 - s) * theta) / sin_theta) + b * (std::sin(s * theta) / sin_theta);
  return r * (1 / norm(r));
}

// Slerp with the angle from acos of the dot product, componentwise unless sin > 1e-9,
// normalised by dividing by the norm. s == 0 gives a back unchanged, so keys stay exact.
inline Quat slerp_acos(const Quat& a, Quat b, double s) {
  if (s == 0) return a;
  double d = dot(a, b);
  if (d < 0) {
    b = -b;
    d = -d;
  }
  double wa = 1 - s, wb = s;
  const double theta = std::acos(std::min(1.0, d));
  if (std::sin(theta) > 1e-9) {
    wa = std::sin((1 - s) * theta) / std::sin(theta);
    wb = std::sin(s * theta) / std::sin(theta);
  }
  const Quat r = a * wa + b * wb;
  const double n = norm(r);
  return n > 0 ? r / n : a;
}

// Componentwise interpolation along the shorter arc, then normalised (times 1 / norm):
// what players that do not slerp show (Blender keys quaternion components as linear
// F-curves).
inline Quat nlerp(const Quat& a, Quat b, double s) {
  if (dot(a, b) < 0) b = -b;
  const Quat r = a * (1 - s) + b * s;
  return r * (1 / norm(r));
}

// ---------------------------------------------------------------------------------------
// Rotating vectors.

inline Vec3 multiply(const Mat3& m, Vec3 v) {
  return {m[0] * v.x + m[1] * v.y + m[2] * v.z, m[3] * v.x + m[4] * v.y + m[5] * v.z,
          m[6] * v.x + m[7] * v.y + m[8] * v.z};
}

// The rotation matrix of a unit quaternion.
inline Mat3 rotation_matrix(const Quat& q) {
  const double x = q.x, y = q.y, z = q.z, w = q.w;
  return {1 - 2 * (y * y + z * z), 2 * (x * y - z * w),     2 * (x * z + y * w),
          2 * (x * y + z * w),     1 - 2 * (x * x + z * z), 2 * (y * z - x * w),
          2 * (x * z - y * w),     2 * (y * z + x * w),     1 - 2 * (x * x + y * y)};
}

// Two ways to rotate a vector, both kept because they round differently: libsim's
// rigid bodies use the matrix (simulate's digests), render uses the sandwich q v q*
// (render's bounds, camera and model matrices).
inline Vec3 rotate_by_matrix(const Quat& q, Vec3 v) { return multiply(rotation_matrix(q), v); }

// q v q* expanded: v + 2w (u x v) + 2 u x (u x v), with u the vector part of q.
inline Vec3 rotate_by_sandwich(const Quat& q, Vec3 v) {
  const Vec3 u{q.x, q.y, q.z};
  const Vec3 t = cross(u, v) * 2.0;
  return v + t * q.w + cross(u, t);
}

// ---------------------------------------------------------------------------------------
// 4x4 transforms.

inline Mat4 multiply(const Mat4& a, const Mat4& b) {
  Mat4 m{};
  for (int col = 0; col < 4; ++col)
    for (int row = 0; row < 4; ++row) {
      double sum = 0;
      for (int k = 0; k < 4; ++k) sum += a[k * 4 + row] * b[col * 4 + k];
      m[col * 4 + row] = sum;
    }
  return m;
}

// An affine transform applied to a point (w = 1, the bottom row ignored).
inline Vec3 transform_point(const Mat4& m, Vec3 p) {
  return {m[0] * p.x + m[4] * p.y + m[8] * p.z + m[12], m[1] * p.x + m[5] * p.y + m[9] * p.z + m[13],
          m[2] * p.x + m[6] * p.y + m[10] * p.z + m[14]};
}

// Rotation then translation, as a part node's matrix: its columns are the axes turned
// by rotate_by_sandwich, so they match what render rotates with.
inline Mat4 rigid_transform(Vec3 translation, const Quat& rotation) {
  const Vec3 x = rotate_by_sandwich(rotation, {1, 0, 0}), y = rotate_by_sandwich(rotation, {0, 1, 0}),
             z = rotate_by_sandwich(rotation, {0, 0, 1});
  return {x.x, x.y, x.z, 0, y.x, y.y, y.z, 0, z.x, z.y, z.z, 0, translation.x, translation.y, translation.z, 1};
}

// The rotation of an affine transform: its columns without scale, then the standard
// matrix-to-quaternion conversion. The result has unit length and w >= 0, so one
// rotation always gives the same one of its two quaternions.
inline Quat rotation_of(const Mat4& m) {
  Vec3 c[3];
  for (int k = 0; k < 3; ++k) c[k] = normalized(Vec3{m[4 * k], m[4 * k + 1], m[4 * k + 2]});
  const double r00 = c[0].x, r11 = c[1].y, r22 = c[2].z;  // r[row][col] = c[col][row]
  const double trace = r00 + r11 + r22;
  Quat q;
  if (trace > 0) {
    const double s = 2 * std::sqrt(1 + trace);
    q = {(c[1].z - c[2].y) / s, (c[2].x - c[0].z) / s, (c[0].y - c[1].x) / s, s / 4};
  } else if (r00 >= r11 && r00 >= r22) {
    const double s = 2 * std::sqrt(std::max(1e-300, 1 + r00 - r11 - r22));
    q = {s / 4, (c[1].x + c[0].y) / s, (c[2].x + c[0].z) / s, (c[1].z - c[2].y) / s};
  } else if (r11 >= r22) {
    const double s = 2 * std::sqrt(std::max(1e-300, 1 + r11 - r00 - r22));
    q = {(c[1].x + c[0].y) / s, s / 4, (c[2].y + c[1].z) / s, (c[2].x - c[0].z) / s};
  } else {
    const double s = 2 * std::sqrt(std::max(1e-300, 1 + r22 - r00 - r11));
    q = {(c[2].x + c[0].z) / s, (c[2].y + c[1].z) / s, s / 4, (c[0].y - c[1].x) / s};
  }
  const double n = norm(q) * (q.w < 0 ? -1 : 1);
  return n != 0 ? q / n : Quat{};
}

}  // namespace shardkit
