#include "slice_planes.h"

#include <cmath>

#include "shardkit/mix64.h"

namespace shardkit::fracture::detail {
namespace {

// Uniform in [0, 1), a function of (seed, axis, cut, draw) only.
double uniform(std::uint64_t seed, int axis, unsigned cut, int draw) {
  std::uint64_t h = mix64(mix64(seed) ^ 0x51ce5ULL);
  h = mix64(h ^ static_cast<std::uint64_t>(axis));
  h = mix64(h ^ cut);
  return unit_interval_of(mix64(h ^ static_cast<std::uint64_t>(draw)));
}

}  // namespace

std::vector<Plane> slice_planes(const SliceGrid& grid, const Vec3& lo, const Vec3& hi, std::uint64_t seed) {
  constexpr double kPi = 3.14159265358979323846;
  std::vector<Plane> planes;
  for (int axis = 0; axis < 3; ++axis) {
    const unsigned n = grid.counts[axis];
    const double spacing = (hi[axis] - lo[axis]) / n;
    // Two axes across this one, for the direction of the tilt.
    Vec3 e{}, u{}, v{};
    e[axis] = 1;
    u[(axis + 1) % 3] = 1;
    v[(axis + 2) % 3] = 1;
    for (unsigned k = 1; k < n; ++k) {
      Vec3 centre = (lo + hi) * 0.5;
      centre[axis] = lo[axis] + spacing * (k + grid.jitter_offset * (2 * uniform(seed, axis, k, 0) - 1));
      const double tilt = grid.jitter_degrees * kPi / 180 * uniform(seed, axis, k, 1);
      const double turn = 2 * kPi * uniform(seed, axis, k, 2);
      const Vec3 normal = e * std::cos(tilt) + (u * std::cos(turn) + v * std::sin(turn)) * std::sin(tilt);
      planes.push_back({normal.x, normal.y, normal.z, -dot(normal, centre)});
    }
  }
  return planes;
}

}  // namespace shardkit::fracture::detail
