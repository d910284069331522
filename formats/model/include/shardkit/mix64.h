// SplitMix64's finaliser (Steele, Lea, Flood 2014): a bijective avalanche mix, the one
// source of every counter-based random number (libsim's streams, fracture's seeds and
// jitter). A random number is mix64 of its counter and key, so none depends on the
// order or the thread it is drawn in.
#pragma once

#include <cstdint>

namespace shardkit {

constexpr std::uint64_t mix64(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// Uniform in [0, 1) from the top 53 bits.
constexpr double unit_interval_of(std::uint64_t bits) { return static_cast<double>(bits >> 11) * 0x1.0p-53; }

}  // namespace shardkit
