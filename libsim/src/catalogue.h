// The catalogue of actions and domains: names, parameters in the Particle System
// API's order, their types and defaults. The parser validates scripts against it and
// fills in defaults; the engine reads ActionCall::args by these names (arg_reader.h),
// never by position.
#pragma once

#include <limits>
#include <string_view>
#include <vector>

#include "shardkit/sim/script.h"

namespace shardkit::sim::detail {

enum class ParamType { Number, Vector, Flag, Domain };

struct ParamSpec {
  const char* name;
  ParamType type;
  bool has_default = false;
  Value default_value = 0.0;
};

struct ActionInfo {
  ActionKind kind;
  const char* name;
  std::vector<ParamSpec> params;
};

struct DomainInfo {
  DomainKind kind;
  const char* name;
  std::vector<ParamSpec> params;  // Union: none (its members are listed instead)
};

constexpr double kEpsilon = 1e-3;  // the API's P_EPS
constexpr double kInfinity = std::numeric_limits<double>::infinity();

const std::vector<ActionInfo>& action_catalogue();
const std::vector<DomainInfo>& domain_catalogue();
const ActionInfo& action_info(ActionKind kind);
const DomainInfo& domain_info(DomainKind kind);
// Exact, case-sensitive names as the API spells them ("Gravity", "Sphere").
const ActionInfo* find_action(std::string_view name);
const DomainInfo* find_domain(std::string_view name);

}  // namespace shardkit::sim::detail
