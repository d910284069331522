#include "mass_properties.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "shardkit/parallel.h"

namespace shardkit::fracture::detail {
namespace {

template <class Visit>
void for_each_face(const std::vector<Triangle>& triangles, const std::vector<std::uint32_t>& faces, Visit visit) {
  if (faces.empty()) {
    for (const Triangle& t : triangles) visit(t);
  } else {
    for (std::uint32_t f : faces) visit(triangles[f]);
  }
}

Vec3 bbox_centre(const std::vector<Vec3>& positions, const std::vector<Triangle>& triangles,
                 const std::vector<std::uint32_t>& faces) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  Vec3 lo{inf, inf, inf}, hi{-inf, -inf, -inf};
  for_each_face(triangles, faces, [&](const Triangle& t) {
    for (std::uint32_t v : t)
      for (int k = 0; k < 3; ++k) {
        lo[k] = std::min(lo[k], positions[v][k]);
        hi[k] = std::max(hi[k], positions[v][k]);
      }
  });
  return lo.x <= hi.x ? (lo + hi) * 0.5 : Vec3{};
}

// Eberly's per-axis subexpressions of the face integrals.
struct Sub {
  double f1, f2, f3, g0, g1, g2;
};
Sub subexpressions(double w0, double w1, double w2) {
  double t0 = w0 + w1, t1 = w0 * w0, t2 = t1 + w1 * t0;
  Sub s;
  s.f1 = t0 + w2;
  s.f2 = t2 + w2 * s.f1;
  s.f3 = w0 * t1 + w1 * t2 + w2 * s.f2;
  s.g0 = s.f2 + w0 * (s.f1 + w0);
  s.g1 = s.f2 + w1 * (s.f1 + w1);
  s.g2 = s.f2 + w2 * (s.f1 + w2);
  return s;
}


// The face integrals of one run of faces, summed in face order.
struct FaceSums {
  double in[10] = {};  // integrals of 1, x, y, z, x^2, y^2, z^2, xy, yz, zx (about o)
  double area = 0;
  void add(const FaceSums& o) {
    for (int i = 0; i < 10; ++i) in[i] += o.in[i];
    area += o.area;
  }
};

template <class Face>
FaceSums face_sums(const std::vector<Vec3>& positions, Vec3 o, std::size_t begin, std::size_t end, Face face) {
  FaceSums sums;
  double* in = sums.in;
  for (std::size_t i = begin; i < end; ++i) {
    const Triangle& t = face(i);
    Vec3 p0 = positions[t[0]] - o, p1 = positions[t[1]] - o, p2 = positions[t[2]] - o;
    Vec3 e1 = p1 - p0, e2 = p2 - p0;
    Vec3 d = cross(e1, e2);
    sums.area += 0.5 * length(d);
    Sub x = subexpressions(p0.x, p1.x, p2.x), y = subexpressions(p0.y, p1.y, p2.y),
        z = subexpressions(p0.z, p1.z, p2.z);
    in[0] += d.x * x.f1;
    in[1] += d.x * x.f2;
    in[2] += d.y * y.f2;
    in[3] += d.z * z.f2;
    in[4] += d.x * x.f3;
    in[5] += d.y * y.f3;
    in[6] += d.z * z.f3;
    in[7] += d.x * (p0.y * x.g0 + p1.y * x.g1 + p2.y * x.g2);
    in[8] += d.y * (p0.z * y.g0 + p1.z * y.g1 + p2.z * y.g2);
    in[9] += d.z * (p0.x * z.g0 + p1.x * z.g1 + p2.x * z.g2);
  }
  return sums;
}

}  // namespace

MassProperties mass_properties(const std::vector<Vec3>& positions, const std::vector<Triangle>& triangles,
                               const std::vector<std::uint32_t>& faces, const Parallel& parallel) {
  const Vec3 o = bbox_centre(positions, triangles, faces);
  // Sums of fixed blocks of faces, added in block order: the same bits for any thread
  // count, and for up to one block the plain running sum.
  const std::size_t n = faces.empty() ? triangles.size() : faces.size();
  auto face = [&](std::size_t i) -> const Triangle& { return triangles[faces.empty() ? i : faces[i]]; };
  FaceSums total;
  for (const FaceSums& b : block_results<FaceSums>(parallel, n, kFacesPerBlock, [&](std::size_t begin, std::size_t end) {
         return face_sums(positions, o, begin, end, face);
       }))
    total.add(b);
  double* in = total.in;
  const double area = total.area;
  const double scale[10] = {1.0 / 6,   1.0 / 24,  1.0 / 24,  1.0 / 24,  1.0 / 60,
                            1.0 / 60,  1.0 / 60,  1.0 / 120, 1.0 / 120, 1.0 / 120};
  for (int i = 0; i < 10; ++i) in[i] *= scale[i];

  MassProperties m;
  m.area = area;
  m.volume = in[0];
  if (m.volume == 0) {
    m.centroid = o;
    return m;
  }
  Vec3 c{in[1] / m.volume, in[2] / m.volume, in[3] / m.volume};  // relative to o
  double ixx = in[5] + in[6] - m.volume * (c.y * c.y + c.z * c.z);
  double iyy = in[4] + in[6] - m.volume * (c.z * c.z + c.x * c.x);
  double izz = in[4] + in[5] - m.volume * (c.x * c.x + c.y * c.y);
  double ixy = -(in[7] - m.volume * c.x * c.y);
  double iyz = -(in[8] - m.volume * c.y * c.z);
  double ixz = -(in[9] - m.volume * c.z * c.x);
  m.inertia = {ixx, ixy, ixz, ixy, iyy, iyz, ixz, iyz, izz};
  m.centroid = c + o;
  return m;
}

double signed_volume(const std::vector<Vec3>& positions, const std::vector<Triangle>& triangles,
                     const std::vector<std::uint32_t>& faces, Vec3 origin, const Parallel& parallel) {
  const std::size_t n = faces.empty() ? triangles.size() : faces.size();
  double six_v = 0;
  for (double b : block_results<double>(parallel, n, kFacesPerBlock, [&](std::size_t begin, std::size_t end) {
         double sum = 0;
         for (std::size_t i = begin; i < end; ++i) {
           const Triangle& t = triangles[faces.empty() ? i : faces[i]];
           sum += dot(positions[t[0]] - origin, cross(positions[t[1]] - origin, positions[t[2]] - origin));
         }
         return sum;
       }))
    six_v += b;
  return six_v / 6;
}

double winding_number(const std::vector<Vec3>& positions, const std::vector<Triangle>& triangles,
                      const std::vector<std::uint32_t>& faces, Vec3 q) {
  double total = 0;
  for_each_face(triangles, faces, [&](const Triangle& t) {
    Vec3 a = positions[t[0]] - q, b = positions[t[1]] - q, c = positions[t[2]] - q;
    double la = length(a), lb = length(b), lc = length(c);
    double numerator = dot(a, cross(b, c));
    double denominator = la * lb * lc + dot(a, b) * lc + dot(b, c) * la + dot(c, a) * lb;
    total += 2 * std::atan2(numerator, denominator);
  });
  return total / (4 * std::numbers::pi);
}

}  // namespace shardkit::fracture::detail
