// fracture --points files (formats/import/read_points.cpp): text "x y z" lines or a
// PLY point cloud. A success gives at least one point, every one finite and in range.
#include "../fuzz_checks.h"
#include "../fuzz_target.h"
#include "shardkit/io/read_points.h"
#include "shardkit/value_range.h"

SHARDKIT_FUZZ_TARGET(points) {
  using namespace shardkit;
  const std::vector<std::uint8_t> bytes(data, data + size);
  Result<std::vector<Vec3>> points = io::read_seed_points(bytes, "fuzz.txt");
  if (!points) return fuzz::require_clean_error(points.error(), "fuzz.txt");
  fuzz::require(!points->empty(), "no points but no error");
  for (const Vec3& p : *points) fuzz::require(position_problem(p) == nullptr, "a point out of range");
}
