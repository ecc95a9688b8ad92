#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string_view>

#include "sim/trajectory.h"

namespace farlab {

inline constexpr std::string_view kTrajectoryFormat = "farlab-trajectory/1";
// The trajectory of a farlab-scenario/2 scenario (SPEC section 7 dynamics, section 8 no-fly cells);
// readers take both.
inline constexpr std::string_view kTrajectoryFormatV2 = "farlab-trajectory/2";

// Reads and checks a trajectory file (SPEC section 5); throws FileError naming file, field and problem.
// It checks the form (actions, cells inside the field, one more cell than actions, metrics),
// not that the actions replay to the cells and metrics: trajectory_disagreements does that.
Trajectory read_trajectory_file(const std::filesystem::path& path);
// Reads and checks a trajectory from parsed JSON; `source_name` stands for the file in messages.
Trajectory trajectory_from_json(const nlohmann::json& json, std::string_view source_name);

// The trajectory as a file holds it, the whole scenario embedded, reward parts and rescue steps
// only if detailed_metrics; throws std::invalid_argument for one its reader would reject.
nlohmann::ordered_json trajectory_to_json(const Trajectory& trajectory);
// The metrics object of a trajectory file: SPEC's seven core metrics (and `lost` when `dynamic`),
// then reward parts and rescue steps (and visits per class when `dynamic`) when `detailed`.
nlohmann::ordered_json metrics_to_json(const Metrics& metrics, bool detailed, bool dynamic = false);

// Writes a trajectory file atomically; std::invalid_argument if invalid, std::system_error on I/O failure.
void write_trajectory_file(const std::filesystem::path& path, const Trajectory& trajectory);

}  // namespace farlab
