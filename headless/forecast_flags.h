#pragma once

#include <CLI/CLI.hpp>

#include <array>

#include "sim/forecast.h"

namespace farlab::headless {

// The forecast flags (SPEC section 11) of `forecast` and `render --overlay forecast`: --members,
// --ticks and --seed into `request`. Returns them, so that a command can tell whether any was given.
std::array<CLI::Option*, 3> add_forecast_flags(CLI::App& command, ForecastRequest& request);

}  // namespace farlab::headless
