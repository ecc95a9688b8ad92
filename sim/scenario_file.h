#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string_view>

#include "sim/json_reader.h"
#include "sim/scenario.h"

namespace farlab {

inline constexpr std::string_view kScenarioFormat = "farlab-scenario/1";
// With a v2 feature (SPEC section 7: dynamics; section 8: no_fly cells).
inline constexpr std::string_view kScenarioFormatV2 = "farlab-scenario/2";
// With a fleet of more than one UAV (SPEC section 10), v2 features or not; readers take all three.
inline constexpr std::string_view kScenarioFormatV3 = "farlab-scenario/3";

// The format a scenario is written in: /3 with a fleet, else /2 when it uses a v2 feature, else /1.
std::string_view scenario_format(const Scenario& scenario);

// Reads and checks a scenario file (SPEC section 5); throws FileError naming file, field and problem.
Scenario read_scenario_file(const std::filesystem::path& path);
// Reads and checks a scenario from parsed JSON; `source_name` stands for the file in messages.
Scenario scenario_from_json(const nlohmann::json& json, std::string_view source_name);
// Reads and checks the scenario held by `field`, naming its problems below the field's path.
Scenario read_scenario_field(const JsonField& field);

// A scenario's "dynamics" object (SPEC section 7) and back; the reader rejects unknown keys and
// wrong types, not out-of-range values (find_dynamics_problem).
Dynamics read_dynamics(const JsonField& field);
nlohmann::ordered_json dynamics_to_json(const Dynamics& dynamics);

// The scenario as a file holds it, keys in SPEC order, params (and dynamics) in full, the
// fleet only when it has more than one UAV, in scenario_format; throws
// std::invalid_argument for a scenario find_scenario_problem rejects, so every file written reads back.
nlohmann::ordered_json scenario_to_json(const Scenario& scenario);
// Writes a scenario file atomically; std::invalid_argument if invalid, std::system_error on I/O failure.
void write_scenario_file(const std::filesystem::path& path, const Scenario& scenario);

}  // namespace farlab
