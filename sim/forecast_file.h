#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string_view>

#include "sim/forecast.h"
#include "sim/scenario.h"

namespace farlab {

inline constexpr std::string_view kForecastFormat = "farlab-forecast/1";

// The forecast as its file holds it (SPEC section 11): the scenario it was made on embedded,
// p_burning[i][y][x] for tick ticks[i], and p_lost per tick for each PoI waiting in the present.
// Precondition: `forecast` was made on a field of `scenario`. Throws std::invalid_argument for a
// scenario find_scenario_problem rejects.
nlohmann::ordered_json forecast_to_json(const Scenario& scenario, const Forecast& forecast);
// Writes a forecast file atomically; std::invalid_argument as above, std::system_error on I/O failure.
void write_forecast_file(const std::filesystem::path& path, const Scenario& scenario, const Forecast& forecast);

}  // namespace farlab
