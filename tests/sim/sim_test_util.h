// Building Script values directly (no parser): ActionCall and DomainSpec with the
// catalogue's defaults filled in after the arguments given.
#pragma once

#include <cstdlib>
#include <vector>

#include "catalogue.h"
#include "shardkit/sim/script.h"

namespace shardkit::sim::test {

inline std::vector<Value> with_defaults(const std::vector<detail::ParamSpec>& params, std::vector<Value> given) {
  for (std::size_t i = given.size(); i < params.size(); ++i) given.push_back(params[i].default_value);
  return given;
}

inline DomainSpec domain(DomainKind kind, std::vector<Value> args = {}) {
  DomainSpec d;
  d.kind = kind;
  d.args = with_defaults(detail::domain_info(kind).params, std::move(args));
  return d;
}

inline DomainSpec union_of(std::vector<DomainSpec> members) {
  DomainSpec d;
  d.kind = DomainKind::Union;
  d.members = std::move(members);
  return d;
}

// A domain as an action argument.
inline Value arg(DomainSpec d) { return std::vector<DomainSpec>{std::move(d)}; }

inline ActionCall action(ActionKind kind, std::vector<Value> args = {}) {
  ActionCall c;
  c.kind = kind;
  c.args = with_defaults(detail::action_info(kind).params, std::move(args));
  return c;
}

inline Vec3 v3(double x, double y, double z) { return {x, y, z}; }

// A one-group script with dt = 1 / fps.
inline Script script(std::vector<Step> steps, double fps = 60, std::size_t capacity = 0) {
  Script s;
  s.fps = fps;
  GroupSpec g;
  g.name = "g";
  g.capacity = capacity;
  g.steps = std::move(steps);
  s.groups.push_back(std::move(g));
  return s;
}

}  // namespace shardkit::sim::test

#include <gtest/gtest.h>

#include "particles.h"
#include "simulation.h"

namespace shardkit::sim::test {

inline detail::Simulation make_sim(const Script& s, unsigned threads = 1, std::uint64_t seed = 1) {
  Result<detail::Simulation> r = detail::Simulation::create(s, {.seed = seed, .threads = threads, .pieces = nullptr});
  if (!r) {
    ADD_FAILURE() << r.error().message;
    std::abort();
  }
  return std::move(r.value());
}

inline std::size_t add_particle(detail::ParticleGroup& g, Vec3 p, Vec3 v = {}) {
  detail::ParticleInit init;
  init.position = p;
  init.velocity = v;
  return g.append(init);
}

}  // namespace shardkit::sim::test
