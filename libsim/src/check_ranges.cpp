#include "check_ranges.h"

#include <string>

#include "script_error.h"

namespace shardkit::sim::detail {
namespace {

// The checks, each naming the owner and the parameter in its message.
class Checker {
 public:
  Checker(const char* owner, const std::vector<ParamSpec>& params, const Bound& bound)
      : owner_(owner), params_(params), bound_(bound) {}

  double number(std::size_t i) const { return std::get<double>(bound_.values[i]); }
  Vec3 vector(std::size_t i) const { return std::get<Vec3>(bound_.values[i]); }

  void at_least(std::size_t i, double low) {
    if (!(number(i) >= low)) fail(i, "must be >= " + number_text(low) + ", got " + number_text(number(i)));
  }
  void above(std::size_t i, double low) {
    if (!(number(i) > low)) fail(i, "must be > " + number_text(low) + ", got " + number_text(number(i)));
  }
  void within(std::size_t i, double low, double high) {
    if (!(number(i) >= low && number(i) <= high))
      fail(i, "must be in [" + number_text(low) + ", " + number_text(high) + "], got " + number_text(number(i)));
  }
  void components_within(std::size_t i, double low, double high) {
    for (int c = 0; c < 3; ++c)
      if (!(vector(i)[c] >= low && vector(i)[c] <= high))
        fail(i, "components must be in [" + number_text(low) + ", " + number_text(high) + "], got " +
                    vector_text(vector(i)));
  }
  void components_at_least(std::size_t i, double low) {
    for (int c = 0; c < 3; ++c)
      if (!(vector(i)[c] >= low))
        fail(i, "components must be >= " + number_text(low) + ", got " + vector_text(vector(i)));
  }
  // number(i) >= number(j), e.g. a maximum against its minimum.
  void not_below(std::size_t i, std::size_t j) {
    if (!(number(i) >= number(j)))
      fail(i, "must be >= " + name(j) + " (" + number_text(number(j)) + "), got " + number_text(number(i)));
  }
  void not_above(std::size_t i, std::size_t j) {
    if (!(number(i) <= number(j)))
      fail(i, "must be <= " + name(j) + " (" + number_text(number(j)) + "), got " + number_text(number(i)));
  }
  void nonzero(std::size_t i) {
    if (vector(i) == Vec3{}) fail(i, "must not be (0, 0, 0)");
  }
  void distinct(std::size_t i, std::size_t j) {
    if (vector(i) == vector(j)) fail(i, "must differ from " + name(j));
  }
  void radii(std::size_t outer, std::size_t inner) {
    at_least(outer, 0);
    at_least(inner, 0);
    not_above(inner, outer);
  }
  void fail_whole(std::size_t i, const std::string& message) {
    fail_at(bound_.offsets[i], std::string(owner_) + ": " + message);
  }

 private:
  std::string name(std::size_t i) const { return params_[i].name; }
  void fail(std::size_t i, const std::string& message) { fail_whole(i, name(i) + " " + message); }
  static std::string vector_text(Vec3 v) {
    std::string text(1, '(');  // appended, not "(" + ..., which trips GCC 12's -Wrestrict
    text.append(number_text(v.x)).append(", ").append(number_text(v.y)).append(", ").append(number_text(v.z));
    return text + ")";
  }

  const char* owner_;
  const std::vector<ParamSpec>& params_;
  const Bound& bound_;
};

// Gravitate, MatchVelocity, MatchRotVelocity, Follow, and the tail of the orbits:
// magnitude, epsilon, max_radius from `first`.
void falloff(Checker& c, std::size_t first) {
  c.above(first + 1, 0);
  c.above(first + 2, 0);
}

}  // namespace

void check_action(const ActionInfo& info, const Bound& bound) {
  Checker c(info.name, info.params, bound);
  using K = ActionKind;
  switch (info.kind) {
    case K::Damping:
    case K::RotDamping:
      c.components_within(0, 0, 1);
      c.at_least(1, 0);
      c.not_below(2, 1);
      break;
    case K::Bounce:
      c.within(0, 0, 1);
      c.at_least(1, 0);
      c.at_least(2, 0);
      break;
    case K::Avoid:
      c.at_least(0, 0);
      c.above(1, 0);
      c.above(2, 0);
      break;
    case K::Explosion:
      c.at_least(1, 0);
      c.above(3, 0);
      c.above(4, 0);
      c.at_least(5, 0);
      break;
    case K::OrbitPoint: falloff(c, 1); break;
    case K::OrbitLine:
      c.nonzero(1);
      falloff(c, 2);
      break;
    case K::Vortex:
      c.nonzero(1);
      c.above(3, 0);
      break;
    case K::SpeedClamp:
      c.at_least(0, 0);
      c.not_below(1, 0);
      break;
    case K::TargetColor: c.at_least(2, 0); break;
    case K::TargetSize:
      c.components_at_least(0, 0);
      c.at_least(1, 0);
      break;
    case K::TargetVelocity:
    case K::TargetRotVelocity: c.at_least(1, 0); break;
    case K::Gravitate:
    case K::MatchVelocity:
    case K::MatchRotVelocity:
    case K::Follow: falloff(c, 0); break;
    case K::KillOld: c.at_least(0, 0); break;
    case K::Source: c.at_least(0, 0); break;
    case K::Restore: c.at_least(0, 0); break;
    case K::Sort: c.nonzero(1); break;
    default: break;
  }
}

void check_domain(const DomainInfo& info, const Bound& bound) {
  Checker c(info.name, info.params, bound);
  using D = DomainKind;
  switch (info.kind) {
    case D::Line: c.distinct(1, 0); break;
    case D::Triangle:
      if (cross(c.vector(1) - c.vector(0), c.vector(2) - c.vector(0)) == Vec3{})
        c.fail_whole(2, "p0, p1 and p2 must not lie on one line");
      break;
    case D::Rectangle:
      if (cross(c.vector(1), c.vector(2)) == Vec3{}) c.fail_whole(2, "u and v must be non-zero and not parallel");
      break;
    case D::Disc:
      c.nonzero(1);
      c.radii(2, 3);
      break;
    case D::Plane: c.nonzero(1); break;
    case D::Cylinder:
      c.distinct(1, 0);
      c.radii(2, 3);
      break;
    case D::Cone:
      c.distinct(1, 0);
      c.radii(2, 3);
      break;
    case D::Sphere: c.radii(1, 2); break;
    case D::Blob: c.above(1, 0); break;
    case D::Pieces: c.at_least(0, 0); break;
    default: break;
  }
}

void check_source_setting(const ParamSpec& param, const Value& value, std::size_t offset) {
  const std::vector<ParamSpec> one{param};
  const Bound bound{{value}, {offset}};
  Checker c("source", one, bound);
  std::string_view name = param.name;
  if (name == "alpha") c.within(0, 0, 1);
  if (name == "size") c.at_least(0, 0);
  if (name == "mass") c.above(0, 0);
}

}  // namespace shardkit::sim::detail
