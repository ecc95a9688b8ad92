#include "headless/dynamics_flags.h"

#include <fmt/format.h>

#include <algorithm>

#include "headless/command.h"

namespace farlab::headless {

void add_dynamics_flags(CLI::App& command, DynamicsFlags& flags, const char* fire_seed_help) {
  const char* fire = kDynamicsGroup;
  command.add_flag("--dynamic", flags.dynamic, "spread the fire, with the defaults below for what is not given")
      ->group(fire);
  command.add_option("--every", flags.every, "the fire ticks after every this many steps (default 10)")->group(fire);
  command
      .add_option("--p-burn", flags.p_burn, "chance a burning neighbour ignites a cell on a tick, 0..1 (default 0.2)")
      ->group(fire);
  command.add_option("--wind-to", flags.wind_to, "where the wind blows: N, NE, E, SE, S, SW, W or NW (default E)")
      ->check(CLI::IsMember({"N", "NE", "E", "SE", "S", "SW", "W", "NW"}))
      ->group(fire);
  command.add_option("--wind-speed", flags.wind_speed, "wind speed in m/s, 0 or more (default 0)")->group(fire);
  if (fire_seed_help)
    command.add_option("--fire-seed", flags.fire_seed, fire_seed_help)->check(CLI::NonNegativeNumber)->group(fire);
  command.add_flag("--flee", flags.flee, "waiting PoIs move away from the fire after each tick")->group(fire);
}

std::optional<Dynamics> requested_dynamics(const DynamicsFlags& f, std::uint64_t default_seed) {
  if (!f.dynamic && !f.every && !f.p_burn && !f.wind_speed && !f.wind_to && !f.fire_seed && !f.flee)
    return std::nullopt;
  Dynamics d;
  d.every = f.every.value_or(d.every);
  d.p_burn = f.p_burn.value_or(d.p_burn);
  d.wind_speed = f.wind_speed.value_or(d.wind_speed);
  if (f.wind_to) d.wind_to = *wind_from_name(*f.wind_to);
  d.seed = f.fire_seed.value_or(default_seed);
  d.flee = f.flee;
  if (auto problem = find_dynamics_problem(d)) {
    std::string flag = problem->field;
    std::replace(flag.begin(), flag.end(), '_', '-');
    throw UsageError(fmt::format("--{}: {}", flag, problem->message));
  }
  return d;
}

}  // namespace farlab::headless
