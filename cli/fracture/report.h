// The --report JSON: what a script or CI job checks after a run.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "settings.h"
#include "shardkit/fracture/fracture.h"

namespace shardkit::cli {

// Everything but the timings: built before the parts are freed, so the timings can
// account for that too.
nlohmann::ordered_json fracture_report(const FractureCommand& cmd, const fracture::FractureOutput& out);

// The report's text with its timings (phase -> milliseconds, in order).
std::string finish_report(nlohmann::ordered_json report, const std::vector<std::pair<std::string, double>>& timings);

}  // namespace shardkit::cli
