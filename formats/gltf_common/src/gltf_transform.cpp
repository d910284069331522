#include "gltf_transform.h"

#include "shardkit/value_range.h"

namespace shardkit::io::detail {

// a(row, col) of the upper 3x3.
static double at(const Mat4& m, int row, int col) { return m[col * 4 + row]; }

double det3(const Mat4& m) {
  return at(m, 0, 0) * (at(m, 1, 1) * at(m, 2, 2) - at(m, 1, 2) * at(m, 2, 1)) -
         at(m, 0, 1) * (at(m, 1, 0) * at(m, 2, 2) - at(m, 1, 2) * at(m, 2, 0)) +
         at(m, 0, 2) * (at(m, 1, 0) * at(m, 2, 1) - at(m, 1, 1) * at(m, 2, 0));
}

NormalMatrix::NormalMatrix(const Mat4& m) {
  // The cofactor matrix is det * inverse-transpose; multiplying by det's sign keeps
  // the direction of inverse-transpose, and renormalising removes |det|.
  double sign = det3(m) < 0 ? -1.0 : 1.0;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      int i1 = (i + 1) % 3, i2 = (i + 2) % 3, j1 = (j + 1) % 3, j2 = (j + 2) % 3;
      double cof = at(m, i1, j1) * at(m, i2, j2) - at(m, i1, j2) * at(m, i2, j1);
      c[i * 3 + j] = sign * cof;
    }
  }
}

Vec3 NormalMatrix::apply(Vec3 n) const { return multiply(c, n); }

Mat4 trs_matrix(Vec3 t, std::array<double, 4> q, Vec3 s) {
  // The rotation matrix's columns, each scaled by s.
  const Mat3 r = rotation_matrix(Quat{q[0], q[1], q[2], q[3]});
  Mat4 m{};
  for (int col = 0; col < 3; ++col)
    for (int row = 0; row < 3; ++row) m[col * 4 + row] = r[row * 3 + col] * s[col];
  m[12] = t.x;
  m[13] = t.y;
  m[14] = t.z;
  m[15] = 1;
  return m;
}

Mat4 local_matrix(const std::vector<double>& matrix, const std::vector<double>& t,
                  const std::vector<double>& r, const std::vector<double>& s) {
  if (matrix.size() == 16) {
    Mat4 m;
    for (int i = 0; i < 16; ++i) m[i] = matrix[i];
    return m;
  }
  Vec3 tv = t.size() == 3 ? Vec3{t[0], t[1], t[2]} : Vec3{};
  std::array<double, 4> q = r.size() == 4 ? std::array<double, 4>{r[0], r[1], r[2], r[3]}
                                          : std::array<double, 4>{0, 0, 0, 1};
  Vec3 sv = s.size() == 3 ? Vec3{s[0], s[1], s[2]} : Vec3{1, 1, 1};
  return trs_matrix(tv, q, sv);
}

const char* bad_local_transform(const std::vector<double>& matrix, const std::vector<double>& t,
                                const std::vector<double>& r, const std::vector<double>& s) {
  auto bad = [](const std::vector<double>& v) {
    return !in_range(v.data(), v.size(), kCoordinateRange);
  };
  if (bad(matrix)) return "matrix";
  if (bad(t)) return "translation";
  if (bad(r)) return "rotation";
  if (bad(s)) return "scale";
  return nullptr;
}

bool usable_world(const Mat4& m) {
  const double det = det3(m);
  return in_range(m.data(), m.size(), kCoordinateRange) && det != 0 && std::isfinite(det);
}

std::string node_label(int index, const std::string& name) {
  return "node " + std::to_string(index) + (name.empty() ? "" : " (" + name + ")");
}

}  // namespace shardkit::io::detail
