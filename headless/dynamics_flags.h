#pragma once

#include <CLI/CLI.hpp>

#include <cstdint>
#include <optional>
#include <string>

#include "sim/dynamics_request.h"

namespace farlab::headless {

// The help group the flags are listed under.
inline constexpr const char* kDynamicsGroup =
    "Spreading fire (SPEC section 7; any of these makes a farlab-scenario/2 field)";

// The spreading-fire flags (SPEC section 7) of `generate` and `experiment`.
// Adds --dynamic, --every, --p-burn, --wind-to, --wind-speed, --flee and, with `fire_seed_help`,
// --fire-seed, in one group of the help.
void add_dynamics_flags(CLI::App& command, DynamicsRequest& flags, const char* fire_seed_help);

// The dynamics the flags ask for, SPEC's defaults for the rest, the fire seed --fire-seed or
// `default_seed`; none without any of the flags. Throws UsageError naming the flag of a bad value.
std::optional<Dynamics> flagged_dynamics(const DynamicsRequest& flags, std::uint64_t default_seed);

}  // namespace farlab::headless
