// render --compare: two EXR frames channel by channel against a tolerance, for
// golden-image checks in CI.
#pragma once

#include "settings.h"

namespace shardkit::cli {

// Prints one line per channel on stdout and writes the --diff image when asked.
// Returns the exit code: 0 within tolerance, 1 beyond it, 2 for input errors
// (an unreadable file, different sizes or channels).
int run_compare(const CompareCommand& cmp);

}  // namespace shardkit::cli
