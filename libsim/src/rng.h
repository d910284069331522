// Counter-based randomness: every random number is a pure function of
// (seed, group, step, action, particle, draw). There is no generator state to share,
// so results cannot depend on thread count or call order (the API's one global
// drand48 stream does; particle-api.md, "Defects").
#pragma once

#include <cmath>
#include <cstdint>

#include "shardkit/mix64.h"

namespace shardkit::sim::detail {

using shardkit::mix64;

// Folding each key part through the mix keeps (a, b) and (b, a) apart.
constexpr std::uint64_t combine(std::uint64_t h, std::uint64_t part) { return mix64(h ^ mix64(part)); }

// The key of one action's execution in one step of one group. Built once per action
// per step; each particle then derives its own stream from it.
struct ActionKey {
  std::uint64_t hash = 0;

  static constexpr ActionKey make(std::uint64_t seed, std::uint64_t group, std::int64_t step,
                                  std::uint64_t action) {
    std::uint64_t h = combine(mix64(seed), group);
    h = combine(h, static_cast<std::uint64_t>(step));
    return {combine(h, action)};
  }
};

// Particle id used for the draws an action makes for the group, not for one
// particle (Source's fractional particle).
constexpr std::uint64_t kGroupDraw = ~std::uint64_t{0};

// The draws of one particle for one action: draw k is mix(stream + k). Cheap to
// create per particle; holds only a counter.
class Draws {
 public:
  constexpr Draws(ActionKey key, std::uint64_t particle) : stream_(combine(key.hash, particle)) {}

  // Uniform in [0, 1) with 53 random bits.
  double uniform() { return unit_interval_of(bits()); }
  // Uniform in (0, 1]: safe under log().
  double uniform_open0() { return static_cast<double>((bits() >> 11) + 1) * 0x1.0p-53; }
  // Standard normal deviate (Box-Muller, one of the pair; two draws).
  double normal() {
    double r = std::sqrt(-2.0 * std::log(uniform_open0()));
    return r * std::cos(6.283185307179586 * uniform());
  }
  std::uint64_t bits() { return mix64(stream_ + 0x632be59bd9b4e019ULL * ++count_); }

 private:
  std::uint64_t stream_;
  std::uint64_t count_ = 0;
};

}  // namespace shardkit::sim::detail
