// Value ranges of actions and domains (docs/script.md lists them): the one place
// they live. Types and finiteness are checked while binding; these are the limits
// that make a value meaningful, e.g. a radius >= 0 or a non-zero normal. Both paths
// ask them: the parser (check_action/check_domain, pointing at the value written)
// and the engine (compile_op, Domain::compile) for Scripts built without a parser.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "bind_args.h"

namespace shardkit::sim::detail {

// A value outside its range: the parameter's index in its catalogue entry, and a
// message that names the parameter but not its owner ("outer_radius must be >= 0, got -1").
struct RangeError {
  std::size_t param = 0;
  std::string message;
};

// values: in the catalogue's order (Bound::values, ActionCall::args, DomainSpec::args).
[[nodiscard]] std::optional<RangeError> action_range_error(const ActionInfo& info, const std::vector<Value>& values);
[[nodiscard]] std::optional<RangeError> domain_range_error(const DomainInfo& info, const std::vector<Value>& values);
// A `source` setting: alpha in [0, 1], size >= 0, mass > 0 (the others need no check).
[[nodiscard]] std::optional<std::string> source_setting_range_error(const char* name, double value);

// Do the patch's edges u and v span an area? The planar domains need a unit normal
// and an invertible Gram matrix, so this tests both.
[[nodiscard]] bool spans_area(Vec3 u, Vec3 v);

// The parser's checks: throw LineError pointing at the offending value.
void check_action(const ActionInfo& info, const Bound& bound);
void check_domain(const DomainInfo& info, const Bound& bound);
void check_source_setting(const ParamSpec& param, const Value& value, std::size_t offset);

}  // namespace shardkit::sim::detail
