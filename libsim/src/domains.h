// Domains: regions of space that actions test points against (contains), draw
// points from (generate) and weigh in unions (size). Semantics from
// particle-api.md's domain table, with its defects fixed (Line tests the segment,
// Disc's size is its area). Computed in double; the particle arrays are float.
#pragma once

#include <vector>

#include "pieces_hook.h"
#include "rng.h"
#include "shardkit/result.h"
#include "shardkit/sim/script.h"
#include "shardkit/vec.h"

namespace shardkit::sim::detail {

// Round-off slack of the inclusive tests, relative to the domain's scale: about
// float precision, so that generate()'s samples still count as inside after the
// particles' float32 storage rounds them.
constexpr double kSlack = 1e-6;

struct Domain {
  DomainKind kind = DomainKind::Point;
  // Geometry, by kind (derived values are precomputed by compile()):
  //  Point p0 | Line p0..p1, u = p1-p0 | Triangle p0,p1,p2, u = p1-p0, v = p2-p0
  //  Rectangle p0 + s u + t v | Disc centre p0, unit basis u, v in its plane
  //  Plane p0 | Box lo = p0, hi = p1 | Cylinder, Cone: p0 (apex), axis u, unit basis b1, b2
  //  Sphere centre p0 | Blob centre p0, sigma = r_out
  Vec3 p0, p1, p2, u, v, b1, b2;
  Vec3 n;            // unit normal of the planar kinds
  double d = 0;      // plane offset: n . x = d
  double r_out = 0, r_in = 0;
  double scale = 1;  // a length that sets the slack
  // Triangle: the 2x2 Gram matrix's inverse for barycentric coordinates.
  double g_uu = 0, g_uv = 0, g_vv = 0, inv_det = 0;
  std::vector<Domain> members;              // Union
  const PiecesBackend* backend = nullptr;   // Pieces
  PiecesFilter pieces;                      // Pieces: which of them

  // Reads the spec by name, checks its ranges (check_ranges.h); errors are
  // "FILE:LINE:COL: Domain: message" at spec.at.
  [[nodiscard]] static Result<Domain> compile(const DomainSpec& spec, const PiecesBackend* backend);

  // Blob's test is random (with Gaussian probability), hence the draws.
  bool contains(Vec3 p, Draws& draws) const;
  // A sample; NaN components when none can be made (a Pieces domain with no piece
  // fast enough).
  Vec3 generate(Draws& draws) const;
  double size() const;

  bool planar() const {
    return kind == DomainKind::Triangle || kind == DomainKind::Rectangle || kind == DomainKind::Disc ||
           kind == DomainKind::Plane;
  }
  // For the planar kinds: is a point of the plane inside the patch?
  bool patch_contains(Vec3 p) const;
};

// Two unit vectors that with n make an orthonormal basis.
void orthonormal_basis(Vec3 n, Vec3& a, Vec3& b);

}  // namespace shardkit::sim::detail
