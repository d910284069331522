// Value ranges of actions and domains (docs/script.md lists them). Types and
// finiteness are checked while binding; these are the limits that make a value
// meaningful, e.g. a radius >= 0 or a non-zero normal.
#pragma once

#include "bind_args.h"

namespace shardkit::sim::detail {

// Throw LineError pointing at the offending value.
void check_action(const ActionInfo& info, const Bound& bound);
void check_domain(const DomainInfo& info, const Bound& bound);

// A `source` setting: alpha in [0, 1], size >= 0, mass > 0 (the others need no check).
void check_source_setting(const ParamSpec& param, const Value& value, std::size_t offset);

}  // namespace shardkit::sim::detail
