// Column-major 4x4 affine transforms as glTF nodes use them. The products and point
// transforms are shardkit/rotation.h's.
#pragma once

#include <array>
#include <string>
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

// Which of a node's matrix, translation, rotation or scale has an entry outside
// kCoordinateRange (value_range.h); null when none has.
const char* bad_local_transform(const std::vector<double>& matrix, const std::vector<double>& t,
                                const std::vector<double>& r, const std::vector<double>& s);

// Whether a composed transform can be used: every entry within kCoordinateRange (the
// product of in-range nodes can still overflow) and an invertible 3x3 part, so normals
// and windings stay defined.
bool usable_world(const Mat4& m);

// "node 3 (Cube)", or "node 3" when it has no name: how messages name a node.
std::string node_label(int index, const std::string& name);

}  // namespace shardkit::io::detail
