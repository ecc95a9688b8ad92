#pragma once

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>

#include "sim/dynamics.h"

namespace farlab {

// What a caller asks of the fire when it draws a field (generate's flags, Python's generate
// arguments): each value given or not, by the names the scenario file gives them.
struct DynamicsRequest {
  bool dynamic = false;  // spread, with SPEC's defaults for what is not given
  std::optional<int> every;
  std::optional<double> p_burn, wind_speed;
  std::optional<std::string> wind_to;  // "N", "NE", ...
  std::optional<std::uint64_t> fire_seed;
  bool flee = false;
};

// A request whose value is out of range or unknown; problem() names it as the scenario file does.
class BadDynamicsRequest : public std::invalid_argument {
 public:
  explicit BadDynamicsRequest(DynamicsProblem problem);
  const DynamicsProblem& problem() const { return problem_; }

 private:
  DynamicsProblem problem_;
};

// The dynamics asked for, SPEC's defaults for the rest and the fire seed `fire_seed` or
// `default_seed`; none when nothing is asked. Throws BadDynamicsRequest.
std::optional<Dynamics> requested_dynamics(const DynamicsRequest& request, std::uint64_t default_seed);

}  // namespace farlab
