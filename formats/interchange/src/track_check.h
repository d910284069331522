// Consistency checks on a Track before any writer uses it. A Track comes from libsim,
// so a broken one is a bug there: the errors are internal, and they keep a half-valid
// file from being written.
#pragma once

#include "shardkit/result.h"
#include "shardkit/track.h"

namespace shardkit::io::detail {

// fps finite and > 0, frames >= 0; every piece has `frames` translations and rotations,
// every group `frames` snapshots, every snapshot equally long arrays; all finite.
Status check_track(const Track& track);

}  // namespace shardkit::io::detail
