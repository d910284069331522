#include "catalogue.h"

namespace shardkit::sim::detail {
namespace {

ParamSpec number(const char* name) { return {name, ParamType::Number}; }
ParamSpec number(const char* name, double d) { return {name, ParamType::Number, true, d}; }
ParamSpec vector(const char* name) { return {name, ParamType::Vector}; }
ParamSpec flag(const char* name) { return {name, ParamType::Flag}; }
ParamSpec flag(const char* name, bool d) { return {name, ParamType::Flag, true, d}; }
ParamSpec domain(const char* name) { return {name, ParamType::Domain}; }

// The falloff parameters shared by the inverse-square actions.
std::vector<ParamSpec> falloff(std::vector<ParamSpec> head) {
  head.push_back(number("magnitude", 1.0));
  head.push_back(number("epsilon", kEpsilon));
  head.push_back(number("max_radius", kInfinity));
  return head;
}

}  // namespace

const std::vector<ActionInfo>& action_catalogue() {
  using K = ActionKind;
  static const std::vector<ActionInfo> table = {
      {K::Gravity, "Gravity", {vector("direction")}},
      {K::Damping, "Damping", {vector("damping"), number("min_velocity", 0.0), number("max_velocity", kInfinity)}},
      {K::RotDamping, "RotDamping", {vector("damping"), number("min_velocity", 0.0), number("max_velocity", kInfinity)}},
      {K::Move, "Move", {flag("move_velocity", true), flag("move_rotational_velocity", true)}},
      {K::Bounce, "Bounce",
       {number("friction"), number("resilience"), number("fric_min_vel", 0.0), domain("domain")}},
      {K::Avoid, "Avoid", {number("magnitude"), number("epsilon", kEpsilon), number("look_ahead"), domain("domain")}},
      // velocity > 0 makes the blast front grow: radius = velocity * time since its block started.
      {K::Explosion, "Explosion",
       {vector("center"), number("radius", 0.0), number("magnitude"), number("sigma"), number("epsilon", kEpsilon),
        number("velocity", 0.0)}},
      {K::OrbitPoint, "OrbitPoint", falloff({vector("center")})},
      {K::OrbitLine, "OrbitLine", falloff({vector("point"), vector("axis")})},
      {K::Vortex, "Vortex",
       {vector("tip"), vector("axis"), number("tightness"), number("max_radius"), number("in_speed"),
        number("up_speed"), number("around_speed")}},
      {K::Jet, "Jet", {domain("domain"), domain("acceleration")}},
      {K::RandomAccel, "RandomAccel", {domain("domain")}},
      {K::RandomDisplace, "RandomDisplace", {domain("domain")}},
      {K::RandomVelocity, "RandomVelocity", {domain("domain")}},
      {K::RandomRotVelocity, "RandomRotVelocity", {domain("domain")}},
      {K::SpeedClamp, "SpeedClamp", {number("min_speed"), number("max_speed")}},
      {K::TargetColor, "TargetColor", {vector("color"), number("alpha"), number("scale")}},
      {K::TargetSize, "TargetSize", {vector("size"), number("scale")}},
      {K::TargetVelocity, "TargetVelocity", {vector("velocity"), number("scale")}},
      {K::TargetRotVelocity, "TargetRotVelocity", {vector("velocity"), number("scale")}},
      {K::Gravitate, "Gravitate", falloff({})},
      {K::MatchVelocity, "MatchVelocity", falloff({})},
      {K::MatchRotVelocity, "MatchRotVelocity", falloff({})},
      {K::Follow, "Follow", falloff({})},
      {K::KillOld, "KillOld", {number("age_limit"), flag("kill_less_than", false)}},
      {K::Sink, "Sink", {flag("kill_inside"), domain("domain")}},
      {K::SinkVelocity, "SinkVelocity", {flag("kill_inside"), domain("domain")}},
      {K::Source, "Source", {number("rate"), domain("domain")}},
      {K::Vertex, "Vertex", {vector("position")}},
      {K::CopyVertexB, "CopyVertexB", {flag("copy_position", true), flag("copy_velocity", false)}},
      {K::Restore, "Restore", {number("time_left"), flag("restore_velocity", true), flag("restore_rotational_velocity", true)}},
      {K::Sort, "Sort", {vector("eye"), vector("look"), flag("front_to_back", false)}},
  };
  return table;
}

const std::vector<DomainInfo>& domain_catalogue() {
  using D = DomainKind;
  static const std::vector<DomainInfo> table = {
      {D::Point, "Point", {vector("point")}},
      {D::Line, "Line", {vector("e0"), vector("e1")}},
      {D::Triangle, "Triangle", {vector("p0"), vector("p1"), vector("p2")}},
      {D::Rectangle, "Rectangle", {vector("origin"), vector("u"), vector("v")}},
      {D::Disc, "Disc", {vector("center"), vector("normal"), number("outer_radius"), number("inner_radius", 0.0)}},
      {D::Plane, "Plane", {vector("point"), vector("normal")}},
      {D::Box, "Box", {vector("e0"), vector("e1")}},
      {D::Cylinder, "Cylinder", {vector("e0"), vector("e1"), number("outer_radius"), number("inner_radius", 0.0)}},
      {D::Cone, "Cone", {vector("apex"), vector("base_center"), number("outer_radius"), number("inner_radius", 0.0)}},
      {D::Sphere, "Sphere", {vector("center"), number("outer_radius"), number("inner_radius", 0.0)}},
      {D::Blob, "Blob", {vector("center"), number("sigma")}},
      {D::Union, "Union", {}},
      {D::Pieces, "Pieces", {number("min_speed", 0.0), flag("intact", true)}},
  };
  return table;
}

const ActionInfo& action_info(ActionKind kind) { return action_catalogue()[static_cast<std::size_t>(kind)]; }
const DomainInfo& domain_info(DomainKind kind) { return domain_catalogue()[static_cast<std::size_t>(kind)]; }

const ActionInfo* find_action(std::string_view name) {
  for (const ActionInfo& a : action_catalogue())
    if (name == a.name) return &a;
  return nullptr;
}

const DomainInfo* find_domain(std::string_view name) {
  for (const DomainInfo& d : domain_catalogue())
    if (name == d.name) return &d;
  return nullptr;
}

}  // namespace shardkit::sim::detail
