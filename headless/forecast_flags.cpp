#include "headless/forecast_flags.h"

#include "headless/numeric_flags.h"
#include "sim/largest_forecast.h"

namespace farlab::headless {

std::array<CLI::Option*, 3> add_forecast_flags(CLI::App& command, ForecastRequest& request) {
  return {add_number_flag(command, "--members", request.members, "how many forecast members (default 1000)",
                          IntegerRange<int>{1, kMostForecastMembers}),
          add_number_flag(command, "--ticks", request.ticks, "how many fire ticks to come (default 30)",
                          IntegerRange<int>{1, kMostForecastTicks}),
          add_number_flag(command, "--seed", request.seed,
                          "the forecaster's seed: member j draws from mix(seed ^ j), never the fire's own (default 0)",
                          kSeeds)};
}

}  // namespace farlab::headless
