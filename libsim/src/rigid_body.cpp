#include "rigid_body.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace shardkit::sim::detail {

Mat3 transpose(const Mat3& m) { return {m[0], m[3], m[6], m[1], m[4], m[7], m[2], m[5], m[8]}; }

Mat3 multiply(const Mat3& a, const Mat3& b) {
  Mat3 r{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) r[3 * i + j] += a[3 * i + k] * b[3 * k + j];
  return r;
}

Mat3 inverse(const Mat3& m) {
  const double c00 = m[4] * m[8] - m[5] * m[7], c01 = m[5] * m[6] - m[3] * m[8], c02 = m[3] * m[7] - m[4] * m[6];
  const double det = m[0] * c00 + m[1] * c01 + m[2] * c02;
  if (det == 0 || !std::isfinite(det)) return Mat3{};
  const double k = 1 / det;
  return {c00 * k,
          (m[2] * m[7] - m[1] * m[8]) * k,
          (m[1] * m[5] - m[2] * m[4]) * k,
          c01 * k,
          (m[0] * m[8] - m[2] * m[6]) * k,
          (m[2] * m[3] - m[0] * m[5]) * k,
          c02 * k,
          (m[1] * m[6] - m[0] * m[7]) * k,
          (m[0] * m[4] - m[1] * m[3]) * k};
}

Quat integrate(const Quat& q, Vec3 w, double dt) {
  const double speed = length(w);
  if (speed == 0 || dt == 0) return q;
  const double half = 0.5 * speed * dt;
  const Vec3 axis = w / speed;
  const double s = std::sin(half);
  const Quat r{axis.x * s, axis.y * s, axis.z * s, std::cos(half)};
  return normalized(r * q);  // rotate by r after q
}

Mat3 world_inverse_inertia(const RigidShape& shape, const Quat& orientation) {
  const Mat3 r = rotation_matrix(orientation);
  return multiply(multiply(r, inverse(shape.inertia)), transpose(r));
}

double lowest_hull_distance(const RigidShape& shape, const RigidState& s, Vec3 point, Vec3 normal) {
  const Mat3 r = rotation_matrix(s.orientation);
  double lowest = std::numeric_limits<double>::infinity();
  for (const Vec3& h : shape.hull) lowest = std::min(lowest, dot(s.position + multiply(r, h) - point, normal));
  return lowest;
}

namespace {

// One impulse at world offset r from the centre of mass along direction d, sized to
// change the point's velocity along d by dv. Returns the impulse magnitude.
double impulse_for(const RigidShape& shape, const Mat3& inv_inertia, Vec3 r, Vec3 d, double dv) {
  const double k = 1 / shape.mass + dot(d, cross(multiply(inv_inertia, cross(r, d)), r));
  return k > 0 ? dv / k : 0;
}

void apply_impulse(const RigidShape& shape, const Mat3& inv_inertia, RigidState& s, Vec3 r, Vec3 impulse) {
  s.velocity = s.velocity + impulse / shape.mass;
  s.angular_velocity = s.angular_velocity + multiply(inv_inertia, cross(r, impulse));
}

// Is q inside the convex polygon the points span in the plane with this normal?
// Points are sorted by angle about their mean; q must be left of every edge.
bool inside_support(std::vector<Vec3> points, Vec3 q, Vec3 normal) {
  Vec3 mean{};
  for (const Vec3& p : points) mean = mean + p / static_cast<double>(points.size());
  Vec3 a = shardkit::normalized(cross(normal, std::fabs(normal.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0}));
  Vec3 b = cross(normal, a);
  std::sort(points.begin(), points.end(), [&](const Vec3& p, const Vec3& r) {
    return std::atan2(dot(p - mean, b), dot(p - mean, a)) < std::atan2(dot(r - mean, b), dot(r - mean, a));
  });
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec3& p = points[i];
    const Vec3& r = points[(i + 1) % points.size()];
    if (dot(cross(r - p, q - p), normal) < 0) return false;
  }
  return true;
}

// A piece lying on a face (three or more contacts around the point under its centre
// of mass) whose contact points all move slower than resting_speed is at rest: it
// stops, rather than creeping on the residue of the contact impulses. One on an edge
// or a corner, or overhanging its support, keeps moving so it can tip over.
void settle_if_resting(const RigidShape& shape, RigidState& s, const std::vector<Vec3>& contacts, Vec3 normal,
                       double resting_speed) {
  if (contacts.size() < 3) return;
  for (const Vec3& offset : contacts)
    if (length(s.velocity + cross(s.angular_velocity, offset)) > resting_speed) return;
  if (length(s.angular_velocity) * shape.radius > resting_speed) return;
  if (!inside_support(contacts, {0, 0, 0}, normal)) return;
  s.velocity = {};
  s.angular_velocity = {};
}

}  // namespace

bool bounce_on_plane(const RigidShape& shape, RigidState& s, Vec3 point, Vec3 normal, double friction,
                     double resilience, double fric_min_vel, double resting_speed, double dt) {
  if (shape.hull.empty() || shape.mass <= 0) return false;
  const Mat3 r = rotation_matrix(s.orientation);
  const Mat3 inv_inertia = world_inverse_inertia(shape, s.orientation);
  std::vector<Vec3> contacts;  // world offsets of the touching hull vertices
  for (const Vec3& h : shape.hull) {
    const Vec3 offset = multiply(r, h);
    const Vec3 v = s.velocity + cross(s.angular_velocity, offset);
    const double distance = dot(s.position + offset - point, normal);
    if (distance + std::min(0.0, dot(v, normal)) * dt <= 0) contacts.push_back(offset);
  }
  if (contacts.empty()) return false;
  // Sequential impulses over the contact points: a few sweeps settle a face resting
  // on the plane (3 or 4 contacts) without favouring one corner.
  for (int sweep = 0; sweep < 4; ++sweep) {
    for (const Vec3& offset : contacts) {
      const Vec3 v = s.velocity + cross(s.angular_velocity, offset);
      const double vn = dot(v, normal);
      if (vn >= 0) continue;
      // Slow approaches do not bounce, so resting contact stays at rest.
      const double e = sweep == 0 && -vn > resting_speed ? resilience : 0.0;
      const double jn = impulse_for(shape, inv_inertia, offset, normal, -(1 + e) * vn);
      apply_impulse(shape, inv_inertia, s, offset, normal * jn);
      const Vec3 vt = (s.velocity + cross(s.angular_velocity, offset));
      const Vec3 slip = vt - normal * dot(vt, normal);
      const double slip_speed = length(slip);
      if (slip_speed == 0) continue;
      const Vec3 t = slip / slip_speed;
      double jt = impulse_for(shape, inv_inertia, offset, t, slip_speed);  // would stop the slip
      if (slip_speed > fric_min_vel) jt = std::min(jt, friction * jn);    // Coulomb limit
      apply_impulse(shape, inv_inertia, s, offset, t * -jt);
    }
  }
  settle_if_resting(shape, s, contacts, normal, resting_speed);
  // No hull vertex may end the step below the plane: predict where Move will put the
  // piece (the same integration it uses) and lift it by what is missing.
  RigidState moved = s;
  moved.position = s.position + s.velocity * dt;
  moved.orientation = integrate(s.orientation, s.angular_velocity, dt);
  const double lowest = lowest_hull_distance(shape, moved, point, normal);
  if (lowest < 0) s.position = s.position - normal * lowest;
  return true;
}

}  // namespace shardkit::sim::detail
