#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace farlab {

// The eight directions the wind blows to (SPEC section 7); N is y - 1.
enum class Wind : std::uint8_t { N, NE, E, SE, S, SW, W, NW };

inline constexpr int kWindCount = 8;
inline constexpr std::array<int, kWindCount> kWindDx = {0, 1, 1, 1, 0, -1, -1, -1};
inline constexpr std::array<int, kWindCount> kWindDy = {-1, -1, 0, 1, 1, 1, 0, -1};

// "N", "NE", ... as scenario files write them.
std::string_view wind_name(Wind wind);
// The direction a name gives, or nothing for any other text.
std::optional<Wind> wind_from_name(std::string_view name);

// How the fire spreads and the PoIs behave on a dynamic field (SPEC section 7). Defaults marked
// [chosen] in SPEC; the wind's direction only matters once wind_speed is above 0.
struct Dynamics {
  int every = 10;       // the fire ticks after every step that is a multiple of this
  double p_burn = 0.2;  // the chance a burning neighbour ignites a cell on a tick, without wind
  Wind wind_to = Wind::E;
  double wind_speed = 0;   // V, in m/s
  std::uint64_t seed = 0;  // the realisation: u(seed, k, c)
  bool flee = false;       // waiting PoIs move away from the fire after each tick

  friend bool operator==(const Dynamics&, const Dynamics&) = default;
};

// A value out of range, named as in the scenario file below "dynamics".
struct DynamicsProblem {
  std::string field;    // e.g. "p_burn"
  std::string message;  // e.g. "must be from 0 to 1"
};

// The first out-of-range or non-finite value, if any.
std::optional<DynamicsProblem> find_dynamics_problem(const Dynamics& dynamics);

}  // namespace farlab
