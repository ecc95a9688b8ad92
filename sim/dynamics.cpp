#include "sim/dynamics.h"

#include <cmath>

namespace farlab {

namespace {
constexpr std::array<std::string_view, kWindCount> kWindNames = {"N", "NE", "E", "SE", "S", "SW", "W", "NW"};
}

std::string_view wind_name(Wind wind) { return kWindNames[static_cast<int>(wind)]; }

std::optional<Wind> wind_from_name(std::string_view name) {
  for (int w = 0; w < kWindCount; ++w)
    if (kWindNames[w] == name) return static_cast<Wind>(w);
  return std::nullopt;
}

std::optional<DynamicsProblem> find_dynamics_problem(const Dynamics& d) {
  if (d.every < 1) return DynamicsProblem{"every", "must be at least 1"};
  if (!(d.p_burn >= 0 && d.p_burn <= 1)) return DynamicsProblem{"p_burn", "must be a number from 0 to 1"};
  if (!std::isfinite(d.wind_speed)) return DynamicsProblem{"wind_speed", "must be a finite number"};
  if (d.wind_speed < 0) return DynamicsProblem{"wind_speed", "must not be negative"};
  if (static_cast<int>(d.wind_to) >= kWindCount) return DynamicsProblem{"wind_to", "is not one of the 8 directions"};
  return std::nullopt;
}

}  // namespace farlab
