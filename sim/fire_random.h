#pragma once

#include <cstdint>

namespace farlab {

// SplitMix64's finaliser (SPEC section 7).
constexpr std::uint64_t mix(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15u;
  std::uint64_t z = x;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9u;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBu;
  return z ^ (z >> 31);
}

// u(seed, k, c): the uniform number in [0, 1) that decides whether cell c ignites on tick k.
// Counter-based, so any program reproduces a fire without replaying a random stream.
constexpr double fire_uniform(std::uint64_t seed, std::uint64_t tick, std::uint64_t cell) {
  const std::uint64_t h = mix(mix(mix(seed) ^ tick) ^ cell);
  return static_cast<double>(h >> 11) * 0x1.0p-53;
}

}  // namespace farlab
