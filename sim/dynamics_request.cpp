#include "sim/dynamics_request.h"

#include <fmt/format.h>

#include <utility>

namespace farlab {

BadDynamicsRequest::BadDynamicsRequest(DynamicsProblem problem)
    : std::invalid_argument(fmt::format("{}: {}", problem.field, problem.message)), problem_(std::move(problem)) {}

std::optional<Dynamics> requested_dynamics(const DynamicsRequest& r, std::uint64_t default_seed) {
  if (!r.dynamic && !r.every && !r.p_burn && !r.wind_speed && !r.wind_to && !r.fire_seed && !r.flee)
    return std::nullopt;
  Dynamics d;
  d.every = r.every.value_or(d.every);
  d.p_burn = r.p_burn.value_or(d.p_burn);
  d.wind_speed = r.wind_speed.value_or(d.wind_speed);
  if (r.wind_to) {
    const auto wind = wind_from_name(*r.wind_to);
    if (!wind) throw BadDynamicsRequest({"wind_to", "must be N, NE, E, SE, S, SW, W or NW"});
    d.wind_to = *wind;
  }
  d.seed = r.fire_seed.value_or(default_seed);
  d.flee = r.flee;
  if (auto problem = find_dynamics_problem(d)) throw BadDynamicsRequest(std::move(*problem));
  return d;
}

}  // namespace farlab
