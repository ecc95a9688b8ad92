#include "headless/dynamics_flags.h"

#include <fmt/format.h>

#include <algorithm>

#include "headless/command.h"
#include "headless/numeric_flags.h"

namespace farlab::headless {

void add_dynamics_flags(CLI::App& command, DynamicsRequest& flags, const char* fire_seed_help) {
  const char* fire = kDynamicsGroup;
  command.add_flag("--dynamic", flags.dynamic, "spread the fire, with the defaults below for what is not given")
      ->group(fire);
  add_number_flag(command, "--every", flags.every, "the fire ticks after every this many steps (default 10)",
                  IntegerRange<int>{1})
      ->group(fire);
  add_number_flag(command, "--p-burn", flags.p_burn,
                  "chance a burning neighbour ignites a cell on a tick (default 0.2)", RealRange{0, 1})
      ->group(fire);
  command.add_option("--wind-to", flags.wind_to, "where the wind blows: N, NE, E, SE, S, SW, W or NW (default E)")
      ->check(CLI::IsMember({"N", "NE", "E", "SE", "S", "SW", "W", "NW"}))
      ->group(fire);
  add_number_flag(command, "--wind-speed", flags.wind_speed, "wind speed in m/s (default 0)", RealRange{0})
      ->group(fire);
  if (fire_seed_help) add_number_flag(command, "--fire-seed", flags.fire_seed, fire_seed_help, kSeeds)->group(fire);
  command.add_flag("--flee", flags.flee, "waiting PoIs move away from the fire after each tick")->group(fire);
}

std::optional<Dynamics> flagged_dynamics(const DynamicsRequest& flags, std::uint64_t default_seed) {
  try {
    return requested_dynamics(flags, default_seed);
  } catch (const BadDynamicsRequest& e) {
    std::string flag = e.problem().field;
    std::replace(flag.begin(), flag.end(), '_', '-');
    throw UsageError(fmt::format("--{}: {}", flag, e.problem().message));
  }
}

}  // namespace farlab::headless
