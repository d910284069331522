// Column-major 4x4 affine transforms as glTF nodes use them. The products and point
// transforms are shardkit/rotation.h's.
#pragma once

#include <array>
#include <vector>

#include "shardkit/rotation.h"
#include "shardkit/vec.h"

namespace shardkit::io::detail {

double det3(const Mat4& m);  // of the upper-left 3x3: negative for a mirroring transform

// Transforms normals by the inverse transpose of m's 3x3 part; the result still has
// to be renormalised. Built from cofactors, so a singular m gives zero, not NaN.
struct NormalMatrix {
  explicit NormalMatrix(const Mat4& m);
  Vec3 apply(Vec3 n) const;
  Mat3 c;
};

// translation * rotation (unit quaternion x, y, z, w) * scale.
Mat4 trs_matrix(Vec3 t, std::array<double, 4> q, Vec3 s);

// A node's local matrix from `matrix` (16 numbers) or its T, R, S vectors.
Mat4 local_matrix(const std::vector<double>& matrix, const std::vector<double>& t,
                  const std::vector<double>& r, const std::vector<double>& s);

}  // namespace shardkit::io::detail
