// The ranges input values are held to, written once for every reader and for the
// libraries' entry points (docs/robustness.md, "Readers"). A value outside its range
// is an input error that names the file and the element: it must never reach CGAL or
// GMP (mpq_set_d traps on NaN and infinity) or overflow on its way to the writers.
//
// Why these bounds:
// - Coordinates (positions, centres, bounding boxes, plane coefficients, and the
//   entries of glTF node matrices and TRS, which scale them): |v| <= 1e18. Floats
//   hold that (the writers store float32), and the products the libraries form stay
//   finite in double: a volume is degree 3 (1e54), an inertia tensor degree 5
//   (1e90), CGAL's plane and orientation predicates degree 3 to 4. A file with 9e18
//   or 3.4e38 in it describes no object anyone fractures.
// - Float values (texture coordinates, animation rotations, particle attributes):
//   finite and |v| <= FLT_MAX, the type they are written as.
// - Derived quantities read from a parts file (volume, area, mass, inertia): finite.
//   They reach no predicate, and the reader gives them back exactly as written (1e300
//   included); from positions within 1e18 the libraries compute none past 1e90.
// What a node transform makes of a position is checked again afterwards with the
// coordinate rule: a product that overflows is the file's fault too.
#pragma once

#include <cfloat>
#include <cmath>
#include <cstddef>

#include "shardkit/model.h"
#include "shardkit/vec.h"

namespace shardkit {

struct ValueRange {
  double limit;      // the largest magnitude allowed
  const char* says;  // how a message describes a value outside it
};

inline constexpr ValueRange kCoordinateRange{1e18, "is NaN, infinite or beyond 1e18"};
inline constexpr ValueRange kFloatRange{FLT_MAX, "is NaN, infinite or beyond the float range"};
inline constexpr ValueRange kDerivedRange{DBL_MAX, "is NaN or infinite"};

// False for NaN (every comparison with NaN is false) and for infinities.
inline bool in_range(double v, const ValueRange& range) { return std::abs(v) <= range.limit; }
inline bool in_range(Vec3 v, const ValueRange& range) {
  return in_range(v.x, range) && in_range(v.y, range) && in_range(v.z, range);
}
inline bool in_range(Vec2 v, const ValueRange& range) {
  return in_range(v.x, range) && in_range(v.y, range);
}
inline bool in_range(const double* v, std::size_t n, const ValueRange& range) {
  for (std::size_t i = 0; i < n; ++i) {
    if (!in_range(v[i], range)) return false;
  }
  return true;
}

// What is wrong with a vertex position, worded for "vertex N <problem>"; null when
// nothing is. Every mesh entry point (the mesh readers, libfracture, libsim) uses it.
inline const char* position_problem(Vec3 p) {
  if (!is_finite(p)) return "has a non-finite coordinate (NaN or Inf)";
  if (!in_range(p, kCoordinateRange)) return "has a coordinate beyond 1e18";
  return nullptr;
}

// What is wrong with a material's factors (they are written as glTF floats, clamped
// to [0, 1]; a NaN or infinite one cannot be), worded for "material 'NAME' <problem>";
// null when nothing is. Every reader of materials uses it.
inline const char* material_problem(const Material& m) {
  if (!in_range(m.base_color.data(), 4, kFloatRange)) return "has a base colour that is NaN, infinite or beyond the float range";
  if (!in_range(m.metallic, kFloatRange)) return "has a metallic factor that is NaN, infinite or beyond the float range";
  if (!in_range(m.roughness, kFloatRange)) return "has a roughness factor that is NaN, infinite or beyond the float range";
  return nullptr;
}

// The first element of `values` (`components` doubles each) outside the range, or
// `values.size() / components` when all are inside.
template <class Values>
std::size_t first_out_of_range(const Values& values, std::size_t components, const ValueRange& range) {
  const std::size_t n = values.size() / components;
  for (std::size_t i = 0; i < n; ++i) {
    if (!in_range(&values[i * components], components, range)) return i;
  }
  return n;
}

}  // namespace shardkit
