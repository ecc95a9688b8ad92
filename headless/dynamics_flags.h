#pragma once

#include <CLI/CLI.hpp>

#include <cstdint>
#include <optional>
#include <string>

#include "sim/dynamics.h"

namespace farlab::headless {

// The spreading-fire flags (SPEC section 7) of `generate` and `experiment`.
struct DynamicsFlags {
  bool dynamic = false;  // --dynamic: spread with the defaults
  std::optional<int> every;
  std::optional<double> p_burn, wind_speed;
  std::optional<std::string> wind_to;
  std::optional<std::uint64_t> fire_seed;
  bool flee = false;
};

// The help group the flags are listed under.
inline constexpr const char* kDynamicsGroup =
    "Spreading fire (SPEC section 7; any of these makes a farlab-scenario/2 field)";

// Adds --dynamic, --every, --p-burn, --wind-to, --wind-speed, --flee and, with `fire_seed_help`,
// --fire-seed, in one group of the help.
void add_dynamics_flags(CLI::App& command, DynamicsFlags& flags, const char* fire_seed_help);

// The dynamics the flags ask for, SPEC's defaults for the rest, the fire seed --fire-seed or
// `default_seed`; none without any of the flags. Throws UsageError naming the flag of a bad value.
std::optional<Dynamics> requested_dynamics(const DynamicsFlags& flags, std::uint64_t default_seed);

}  // namespace farlab::headless
