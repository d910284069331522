// The --report JSON: what a script or CI job checks after a run.
#pragma once

#include <string>

#include "settings.h"
#include "shardkit/fracture/fracture.h"

namespace shardkit::cli {

std::string fracture_report_json(const FractureCommand& cmd, const fracture::FractureOutput& out);

}  // namespace shardkit::cli
