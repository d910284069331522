#include "check_ranges.h"

#include <stdexcept>
#include <string>

#include "script_error.h"

namespace shardkit::sim::detail {
namespace {

std::string vector_text(Vec3 v) {
  std::string text(1, '(');  // appended, not "(" + ..., which trips GCC 12's -Wrestrict
  text.append(number_text(v.x)).append(", ").append(number_text(v.y)).append(", ").append(number_text(v.z));
  return text + ")";
}

// The rules, each naming the parameter in its message. Parameters are looked up by
// their catalogue names, so reordering catalogue.cpp cannot point a rule at the
// wrong value; a name the entry lacks is a bug here and throws (the parser and the
// simulator turn that into an internal error). The first broken rule is kept.
class Checker {
 public:
  Checker(const std::vector<ParamSpec>& params, const std::vector<Value>& values) : params_(params), values_(values) {}

  double number(std::string_view name) const { return std::get<double>(values_.at(index(name))); }
  Vec3 vector(std::string_view name) const { return std::get<Vec3>(values_.at(index(name))); }

  void at_least(std::string_view p, double low) {
    if (!(number(p) >= low)) fail(p, "must be >= " + number_text(low) + ", got " + number_text(number(p)));
  }
  void above(std::string_view p, double low) {
    if (!(number(p) > low)) fail(p, "must be > " + number_text(low) + ", got " + number_text(number(p)));
  }
  void within(std::string_view p, double low, double high) {
    if (!(number(p) >= low && number(p) <= high))
      fail(p, "must be in [" + number_text(low) + ", " + number_text(high) + "], got " + number_text(number(p)));
  }
  void components_within(std::string_view p, double low, double high) {
    for (int c = 0; c < 3; ++c)
      if (!(vector(p)[c] >= low && vector(p)[c] <= high))
        fail(p, "components must be in [" + number_text(low) + ", " + number_text(high) + "], got " +
                    vector_text(vector(p)));
  }
  void components_at_least(std::string_view p, double low) {
    for (int c = 0; c < 3; ++c)
      if (!(vector(p)[c] >= low)) fail(p, "components must be >= " + number_text(low) + ", got " + vector_text(vector(p)));
  }
  // A maximum against its minimum: number(p) >= number(q).
  void not_below(std::string_view p, std::string_view q) {
    if (!(number(p) >= number(q)))
      fail(p, "must be >= " + std::string(q) + " (" + number_text(number(q)) + "), got " + number_text(number(p)));
  }
  void not_above(std::string_view p, std::string_view q) {
    if (!(number(p) <= number(q)))
      fail(p, "must be <= " + std::string(q) + " (" + number_text(number(q)) + "), got " + number_text(number(p)));
  }
  // A direction the engine normalises: its length must not be (or round to) zero.
  void nonzero(std::string_view p) {
    if (!(length(vector(p)) > 0)) fail(p, "must not be (0, 0, 0)");
  }
  // Two ends of an axis or segment.
  void distinct(std::string_view p, std::string_view q) {
    if (!(length(vector(p) - vector(q)) > 0)) fail(p, "must differ from " + std::string(q));
  }
  void radii(std::string_view outer, std::string_view inner) {
    at_least(outer, 0);
    at_least(inner, 0);
    not_above(inner, outer);
  }
  // A rule about several parameters, reported at `p` with a message of its own.
  void fail_whole(std::string_view p, std::string message) {
    if (!error_) error_ = RangeError{index(p), std::move(message)};
  }

  std::optional<RangeError> result() && { return std::move(error_); }

 private:
  std::size_t index(std::string_view name) const {
    for (std::size_t i = 0; i < params_.size(); ++i)
      if (name == params_[i].name) return i;
    throw std::logic_error("range rule for unknown parameter '" + std::string(name) + "'");
  }
  void fail(std::string_view p, const std::string& message) { fail_whole(p, std::string(p) + " " + message); }

  const std::vector<ParamSpec>& params_;
  const std::vector<Value>& values_;
  std::optional<RangeError> error_;
};

// Gravitate, MatchVelocity, MatchRotVelocity, Follow, and the tail of the orbits.
void falloff(Checker& c) {
  c.above("epsilon", 0);
  c.above("max_radius", 0);
}

void action_rules(ActionKind kind, Checker& c) {
  using K = ActionKind;
  switch (kind) {
    case K::Damping:
    case K::RotDamping:
      c.components_within("damping", 0, 1);
      c.at_least("min_velocity", 0);
      c.not_below("max_velocity", "min_velocity");
      break;
    case K::Bounce:
      c.within("friction", 0, 1);
      c.at_least("resilience", 0);
      c.at_least("fric_min_vel", 0);
      break;
    case K::Avoid:
      c.at_least("magnitude", 0);
      c.above("epsilon", 0);
      c.above("look_ahead", 0);
      break;
    case K::Explosion:
      c.at_least("radius", 0);
      c.above("sigma", 0);
      c.above("epsilon", 0);
      c.at_least("velocity", 0);
      break;
    case K::OrbitPoint: falloff(c); break;
    case K::OrbitLine:
      c.nonzero("axis");
      falloff(c);
      break;
    case K::Vortex:
      c.nonzero("axis");
      c.above("max_radius", 0);
      break;
    case K::SpeedClamp:
      c.at_least("min_speed", 0);
      c.not_below("max_speed", "min_speed");
      break;
    case K::TargetColor: c.at_least("scale", 0); break;
    case K::TargetSize:
      c.components_at_least("size", 0);
      c.at_least("scale", 0);
      break;
    case K::TargetVelocity:
    case K::TargetRotVelocity: c.at_least("scale", 0); break;
    case K::Gravitate:
    case K::MatchVelocity:
    case K::MatchRotVelocity:
    case K::Follow: falloff(c); break;
    case K::KillOld: c.at_least("age_limit", 0); break;
    case K::Source: c.at_least("rate", 0); break;
    case K::Restore: c.at_least("time_left", 0); break;
    case K::Sort: c.nonzero("look"); break;
    default: break;
  }
}

void domain_rules(DomainKind kind, Checker& c) {
  using D = DomainKind;
  switch (kind) {
    case D::Line: c.distinct("e1", "e0"); break;
    case D::Triangle:
      if (!spans_area(c.vector("p1") - c.vector("p0"), c.vector("p2") - c.vector("p0")))
        c.fail_whole("p2", "p0, p1 and p2 must not lie on one line");
      break;
    case D::Rectangle:
      if (!spans_area(c.vector("u"), c.vector("v"))) c.fail_whole("v", "u and v must be non-zero and not parallel");
      break;
    case D::Disc:
      c.nonzero("normal");
      c.radii("outer_radius", "inner_radius");
      break;
    case D::Plane: c.nonzero("normal"); break;
    case D::Cylinder:
      c.distinct("e1", "e0");
      c.radii("outer_radius", "inner_radius");
      break;
    case D::Cone:
      c.distinct("base_center", "apex");
      c.radii("outer_radius", "inner_radius");
      break;
    case D::Sphere: c.radii("outer_radius", "inner_radius"); break;
    case D::Blob: c.above("sigma", 0); break;
    case D::Pieces: c.at_least("min_speed", 0); break;
    default: break;
  }
}

}  // namespace

bool spans_area(Vec3 u, Vec3 v) {
  const double det = dot(u, u) * dot(v, v) - dot(u, v) * dot(u, v);
  return length(cross(u, v)) > 0 && det > 0;
}

std::optional<RangeError> action_range_error(const ActionInfo& info, const std::vector<Value>& values) {
  Checker c(info.params, values);
  action_rules(info.kind, c);
  return std::move(c).result();
}

std::optional<RangeError> domain_range_error(const DomainInfo& info, const std::vector<Value>& values) {
  Checker c(info.params, values);
  domain_rules(info.kind, c);
  return std::move(c).result();
}

std::optional<std::string> source_setting_range_error(const char* name, double value) {
  const std::vector<ParamSpec> one{{name, ParamType::Number}};
  const std::vector<Value> values{value};
  Checker c(one, values);
  const std::string_view key = name;
  if (key == "alpha") c.within(key, 0, 1);
  if (key == "size") c.at_least(key, 0);
  if (key == "mass") c.above(key, 0);
  std::optional<RangeError> e = std::move(c).result();
  if (!e) return std::nullopt;
  return std::move(e->message);
}

void check_action(const ActionInfo& info, const Bound& bound) {
  if (std::optional<RangeError> e = action_range_error(info, bound.values))
    fail_at(bound.offsets[e->param], std::string(info.name) + ": " + e->message);
}

void check_domain(const DomainInfo& info, const Bound& bound) {
  if (std::optional<RangeError> e = domain_range_error(info, bound.values))
    fail_at(bound.offsets[e->param], std::string(info.name) + ": " + e->message);
}

void check_source_setting(const ParamSpec& param, const Value& value, std::size_t offset) {
  const double* number = std::get_if<double>(&value);
  if (!number) return;
  if (std::optional<std::string> e = source_setting_range_error(param.name, *number)) fail_at(offset, "source: " + *e);
}

}  // namespace shardkit::sim::detail
