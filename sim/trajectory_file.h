#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string_view>
#include <variant>

#include "sim/trajectory.h"

namespace farlab {

inline constexpr std::string_view kTrajectoryFormat = "farlab-trajectory/1";
// The trajectory of a farlab-scenario/2 scenario (SPEC section 7 dynamics, section 8 no-fly cells).
inline constexpr std::string_view kTrajectoryFormatV2 = "farlab-trajectory/2";
// A fleet's (SPEC section 10): joint actions, K cells per entry, the fleet's metrics.
inline constexpr std::string_view kTrajectoryFormatV3 = "farlab-trajectory/3";

// The format of a trajectory flown on `scenario`: /3 with a fleet, /2 with a v2 feature, else /1.
std::string_view trajectory_format(const Scenario& scenario);

// Reads and checks a lone UAV's trajectory file, /1 or /2 (SPEC section 5); throws FileError naming
// file, field and problem, a fleet's /3 file included.
// It checks the form (actions, cells inside the field, one more cell than actions, metrics),
// not that the actions replay to the cells and metrics: trajectory_disagreements does that.
Trajectory read_trajectory_file(const std::filesystem::path& path);
// Reads and checks a trajectory from parsed JSON; `source_name` stands for the file in messages.
Trajectory trajectory_from_json(const nlohmann::json& json, std::string_view source_name);

// A trajectory file of any version: a lone UAV's (/1, /2) or a fleet's (/3).
using AnyTrajectory = std::variant<Trajectory, FleetTrajectory>;
// Reads and checks any trajectory file as read_trajectory_file does; of a fleet's, also that each
// joint step has one letter per UAV, "-" exactly for the UAVs done flying by the replay so far
// (FileError naming the joint step and the UAV).
AnyTrajectory read_any_trajectory_file(const std::filesystem::path& path);
AnyTrajectory any_trajectory_from_json(const nlohmann::json& json, std::string_view source_name);

// The trajectory as a file holds it, the whole scenario embedded, reward parts and rescue steps
// only if detailed_metrics; throws std::invalid_argument for one its reader would reject.
nlohmann::ordered_json trajectory_to_json(const Trajectory& trajectory);
// A fleet's, "-" for the UAVs the replay of its actions has done flying.
nlohmann::ordered_json trajectory_to_json(const FleetTrajectory& trajectory);
// The metrics object of a trajectory file: SPEC's seven core metrics (and `lost` when `dynamic`),
// then reward parts and rescue steps (and visits per class when `dynamic`) when `detailed`.
nlohmann::ordered_json metrics_to_json(const Metrics& metrics, bool detailed, bool dynamic = false);
// A fleet's (SPEC section 10): its Metrics as a lone UAV's, then `landed` and `uavs`, one per UAV.
nlohmann::ordered_json metrics_to_json(const FleetMetrics& metrics, bool detailed, bool dynamic = false);

// Writes a trajectory file atomically; std::invalid_argument if invalid, std::system_error on I/O failure.
void write_trajectory_file(const std::filesystem::path& path, const Trajectory& trajectory);
void write_trajectory_file(const std::filesystem::path& path, const FleetTrajectory& trajectory);

}  // namespace farlab
