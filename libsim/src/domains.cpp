#include "domains.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "arg_reader.h"
#include "catalogue.h"
#include "check_ranges.h"

namespace shardkit::sim::detail {
namespace {

constexpr double kPi = 3.14159265358979323846;

Error domain_error(const DomainSpec& s, const std::string& what) {
  return input_error(located(s.at, std::string(domain_info(s.kind).name) + ": " + what));
}

float to_float(double x) { return static_cast<float>(x); }

// Radius uniform by area in the annulus r_in..r_out.
double annulus_radius(double r_in, double r_out, double u) {
  return std::sqrt(r_in * r_in + u * (r_out * r_out - r_in * r_in));
}

bool in_band(double r, double lo, double hi, double slack) { return r >= lo - slack && r <= hi + slack; }

// Planar patches: triangle and rectangle share the Gram-matrix solve for (s, t) with
// x = p0 + s u + t v.
void patch_coordinates(const Domain& d, Vec3 p, double& s, double& t) {
  Vec3 w = p - d.p0;
  double a = dot(w, d.u), b = dot(w, d.v);
  s = (d.g_vv * a - d.g_uv * b) * d.inv_det;
  t = (d.g_uu * b - d.g_uv * a) * d.inv_det;
}

// Needs u and v to span an area (spans_area); compile() rejects the domain otherwise.
void set_patch(Domain& d) {
  double det = dot(d.u, d.u) * dot(d.v, d.v) - dot(d.u, d.v) * dot(d.u, d.v);
  d.n = normalized(cross(d.u, d.v));
  d.d = dot(d.n, d.p0);
  d.g_uu = dot(d.u, d.u);
  d.g_uv = dot(d.u, d.v);
  d.g_vv = dot(d.v, d.v);
  d.inv_det = 1.0 / det;
  d.scale = std::sqrt(std::max(d.g_uu, d.g_vv));
}

// Cylinder and cone, from the ends named start and end (compile() rejects equal ends).
void set_axis(Domain& d, ArgReader& r, const char* start, const char* end) {
  d.p0 = r.vector(start);
  d.u = r.vector(end) - d.p0;
  d.r_out = r.number("outer_radius");
  d.r_in = r.number("inner_radius");
  orthonormal_basis(normalized(d.u), d.b1, d.b2);
  d.scale = std::max(length(d.u), d.r_out);
}

// Axial fraction a and distance from the axis of p, for cylinder and cone.
void axial(const Domain& d, Vec3 p, double& a, double& r) {
  Vec3 w = p - d.p0;
  a = dot(w, d.u) / dot(d.u, d.u);
  r = length(w - d.u * a);
}

// The geometry from the parameters, read by name. It only derives: compile() checks
// the ranges (check_ranges.h) and throws away a domain that breaks one.
void read_geometry(Domain& d, ArgReader& r) {
  using K = DomainKind;
  switch (d.kind) {
    case K::Point:
      d.p0 = r.vector("point");
      break;
    case K::Line:
      d.p0 = r.vector("e0");
      d.p1 = r.vector("e1");
      d.u = d.p1 - d.p0;
      d.scale = std::max(length(d.u), 1e-300);
      break;
    case K::Triangle:
      d.p0 = r.vector("p0");
      d.p1 = r.vector("p1");
      d.p2 = r.vector("p2");
      d.u = d.p1 - d.p0;
      d.v = d.p2 - d.p0;
      set_patch(d);
      break;
    case K::Rectangle:
      d.p0 = r.vector("origin");
      d.u = r.vector("u");
      d.v = r.vector("v");
      set_patch(d);
      break;
    case K::Disc:
      d.p0 = r.vector("center");
      d.n = normalized(r.vector("normal"));
      d.r_out = r.number("outer_radius");
      d.r_in = r.number("inner_radius");
      orthonormal_basis(d.n, d.u, d.v);
      d.d = dot(d.n, d.p0);
      d.scale = std::max(d.r_out, 1e-300);
      break;
    case K::Plane:
      d.p0 = r.vector("point");
      d.n = normalized(r.vector("normal"));
      d.d = dot(d.n, d.p0);
      d.scale = std::max(1.0, length(d.p0));
      break;
    case K::Box: {
      Vec3 a = r.vector("e0"), b = r.vector("e1");
      d.p0 = {std::min(a.x, b.x), std::min(a.y, b.y), std::min(a.z, b.z)};
      d.p1 = {std::max(a.x, b.x), std::max(a.y, b.y), std::max(a.z, b.z)};
      d.scale = std::max(length(d.p1 - d.p0), 1e-300);
      break;
    }
    case K::Cylinder: set_axis(d, r, "e0", "e1"); break;
    case K::Cone: set_axis(d, r, "apex", "base_center"); break;
    case K::Sphere:
      d.p0 = r.vector("center");
      d.r_out = r.number("outer_radius");
      d.r_in = r.number("inner_radius");
      d.scale = std::max(d.r_out, 1e-300);
      break;
    case K::Blob:
      d.p0 = r.vector("center");
      d.r_out = r.number("sigma");
      break;
    case K::Union: break;  // members, not parameters
    case K::Pieces: d.pieces = {.min_speed = r.number("min_speed"), .intact = r.flag("intact")}; break;
  }
}

Status compile_members(Domain& d, const DomainSpec& spec, const PiecesBackend* backend) {
  if (spec.members.empty()) return domain_error(spec, "it has no members");
  for (const DomainSpec& m : spec.members) {
    Result<Domain> md = Domain::compile(m, backend);
    if (!md) return md.error();
    d.members.push_back(std::move(md.value()));
  }
  return {};
}

// Isotropic unit vector by rejection from the cube: only arithmetic and sqrt, which
// IEEE rounds exactly, so the bits do not depend on the libm (and it is faster than
// three normal deviates). Accepts about half the tries.
Vec3 unit_direction(Draws& draws) {
  for (;;) {
    Vec3 g{2 * draws.uniform() - 1, 2 * draws.uniform() - 1, 2 * draws.uniform() - 1};
    double len2 = dot(g, g);
    if (len2 <= 1 && len2 > 1e-12) return g / std::sqrt(len2);
  }
}

// (cos, sin) of a uniform angle, the same way in two dimensions.
void unit_circle(Draws& draws, double& c, double& s) {
  for (;;) {
    double x = 2 * draws.uniform() - 1, y = 2 * draws.uniform() - 1, len2 = x * x + y * y;
    if (len2 <= 1 && len2 > 1e-12) {
      double len = std::sqrt(len2);
      c = x / len;
      s = y / len;
      return;
    }
  }
}

}  // namespace

void orthonormal_basis(Vec3 n, Vec3& a, Vec3& b) {
  // Cross with the world axis least aligned with n: well conditioned for every n.
  Vec3 axis = std::fabs(n.x) < 0.6 ? Vec3{1, 0, 0} : (std::fabs(n.y) < 0.6 ? Vec3{0, 1, 0} : Vec3{0, 0, 1});
  a = normalized(cross(n, axis));
  b = cross(n, a);
}

Result<Domain> Domain::compile(const DomainSpec& spec, const PiecesBackend* backend) {
  Domain d;
  d.kind = spec.kind;
  // Read first: a spec that disagrees with the catalogue is an internal error, and
  // only a spec that agrees can be range-checked. A rejected d is thrown away.
  ArgReader args(spec);
  read_geometry(d, args);
  if (Status s = args.finish(); !s) return s.error();
  if (std::optional<RangeError> e = domain_range_error(domain_info(spec.kind), spec.args))
    return domain_error(spec, e->message);
  if (spec.kind == DomainKind::Union)
    if (Status s = compile_members(d, spec, backend); !s) return s.error();
  if (spec.kind == DomainKind::Pieces) {
    if (backend == nullptr) return domain_error(spec, "there are no pieces in this simulation");
    d.backend = backend;
  }
  return d;
}

bool Domain::patch_contains(Vec3 p) const {
  switch (kind) {
    case DomainKind::Triangle: {
      double s, t;
      patch_coordinates(*this, p, s, t);
      return s >= -kSlack && t >= -kSlack && s + t <= 1 + kSlack;
    }
    case DomainKind::Rectangle: {
      double s, t;
      patch_coordinates(*this, p, s, t);
      return s >= -kSlack && t >= -kSlack && s <= 1 + kSlack && t <= 1 + kSlack;
    }
    case DomainKind::Disc: {
      Vec3 w = p - p0;
      double r = length(w - n * dot(n, w));
      return in_band(r, r_in, r_out, kSlack * scale);
    }
    default:
      return true;  // Plane: unbounded
  }
}

bool Domain::contains(Vec3 p, Draws& draws) const {
  using K = DomainKind;
  switch (kind) {
    case K::Point:  // exact, as the API; compared at the particles' float precision
      return to_float(p.x) == to_float(p0.x) && to_float(p.y) == to_float(p0.y) && to_float(p.z) == to_float(p0.z);
    case K::Line: {  // the segment, not the API's ray
      double uu = dot(u, u);
      double t = uu > 0 ? dot(p - p0, u) / uu : 0.0;
      if (t < -kSlack || t > 1 + kSlack) return false;
      return length(p - (p0 + u * std::clamp(t, 0.0, 1.0))) <= kEpsilon;
    }
    case K::Triangle:
    case K::Rectangle:
    case K::Disc:
      return std::fabs(dot(n, p) - d) <= kEpsilon && patch_contains(p);
    case K::Plane:
      return dot(n, p - p0) >= -kSlack * scale;
    case K::Box: {
      double s = kSlack * scale;
      return p.x >= p0.x - s && p.y >= p0.y - s && p.z >= p0.z - s && p.x <= p1.x + s && p.y <= p1.y + s &&
             p.z <= p1.z + s;
    }
    case K::Cylinder:
    case K::Cone: {
      double a, r;
      axial(*this, p, a, r);
      if (a < -kSlack || a > 1 + kSlack) return false;
      double k = kind == K::Cone ? std::clamp(a, 0.0, 1.0) : 1.0;  // the cone's band widens from the apex
      return in_band(r, r_in * k, r_out * k, kSlack * scale);
    }
    case K::Sphere:
      return in_band(length(p - p0), r_in, r_out, kSlack * scale);
    case K::Blob: {  // probability exp(-r^2 / (2 sigma^2)): 1 at the centre
      if (r_out <= 0) return false;
      Vec3 w = p - p0;
      return draws.uniform() < std::exp(-dot(w, w) / (2 * r_out * r_out));
    }
    case K::Union:
      for (const Domain& m : members)
        if (m.contains(p, draws)) return true;
      return false;
    case K::Pieces:
      return backend->surface_contains(pieces, p);
  }
  return false;
}

Vec3 Domain::generate(Draws& draws) const {
  using K = DomainKind;
  switch (kind) {
    case K::Point:
    case K::Plane:  // the API generates the plane's point
      return p0;
    case K::Line:
      return p0 + u * draws.uniform();
    case K::Triangle: {
      double s = draws.uniform(), t = draws.uniform();
      if (s + t > 1) {  // fold the far half of the parallelogram back: uniform on the triangle
        s = 1 - s;
        t = 1 - t;
      }
      return p0 + u * s + v * t;
    }
    case K::Rectangle: {
      double s = draws.uniform(), t = draws.uniform();
      return p0 + u * s + v * t;
    }
    case K::Disc: {
      double r = annulus_radius(r_in, r_out, draws.uniform()), c, sn;
      unit_circle(draws, c, sn);
      return p0 + (u * c + v * sn) * r;
    }
    case K::Box: {
      double x = draws.uniform(), y = draws.uniform(), z = draws.uniform();
      return {p0.x + (p1.x - p0.x) * x, p0.y + (p1.y - p0.y) * y, p0.z + (p1.z - p0.z) * z};
    }
    case K::Cylinder:
    case K::Cone: {
      // Uniform by volume: a cone's cross-section grows as a^2, so a = cbrt(uniform).
      double a = kind == K::Cone ? std::cbrt(draws.uniform()) : draws.uniform();
      double k = kind == K::Cone ? a : 1.0;
      double r = annulus_radius(r_in * k, r_out * k, draws.uniform()), c, sn;
      unit_circle(draws, c, sn);
      return p0 + u * a + (b1 * c + b2 * sn) * r;
    }
    case K::Sphere: {
      Vec3 dir = unit_direction(draws);
      double r3 = r_in * r_in * r_in, R3 = r_out * r_out * r_out;
      return p0 + dir * std::cbrt(r3 + draws.uniform() * (R3 - r3));
    }
    case K::Blob:
      return p0 + Vec3{draws.normal(), draws.normal(), draws.normal()} * r_out;
    case K::Union: {
      // A member chosen by size, so the union samples uniformly when members are
      // disjoint and of one dimension. All sizes zero: uniformly by member.
      double total = 0;
      for (const Domain& m : members) total += m.size();
      double x = draws.uniform();
      if (!(total > 0)) return members[std::min(members.size() - 1, std::size_t(x * members.size()))].generate(draws);
      double acc = 0;
      for (const Domain& m : members) {
        acc += m.size() / total;
        if (x < acc) return m.generate(draws);
      }
      return members.back().generate(draws);
    }
    case K::Pieces: {
      Vec3 out;
      if (backend->surface_generate(pieces, draws, out)) return out;
      break;
    }
  }
  double nan = std::numeric_limits<double>::quiet_NaN();
  return {nan, nan, nan};
}

double Domain::size() const {
  using K = DomainKind;
  switch (kind) {
    case K::Point:
    case K::Plane:
    case K::Blob:
      return 1;
    case K::Line:
      return length(u);
    case K::Triangle:
      return 0.5 * length(cross(u, v));
    case K::Rectangle:
      return length(cross(u, v));
    case K::Disc:  // its area (the API says 1)
      return kPi * (r_out * r_out - r_in * r_in);
    case K::Box:
      return (p1.x - p0.x) * (p1.y - p0.y) * (p1.z - p0.z);
    case K::Cylinder:
      return kPi * (r_out * r_out - r_in * r_in) * length(u);
    case K::Cone:
      return kPi * (r_out * r_out - r_in * r_in) * length(u) / 3;
    case K::Sphere:
      return 4.0 / 3.0 * kPi * (r_out * r_out * r_out - r_in * r_in * r_in);
    case K::Union: {
      double total = 0;
      for (const Domain& m : members) total += m.size();
      return total;
    }
    case K::Pieces:
      return backend->surface_size(pieces);
  }
  return 0;
}

}  // namespace shardkit::sim::detail
