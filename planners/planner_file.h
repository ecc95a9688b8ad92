#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <string_view>

#include "planners/planner.h"
#include "planners/registry.h"

namespace farlab {

// A trained planner as a file (farlab-planner/1), written by `train --save-planner` and the
// window's "Save trained planner": the planner's name and preset, the scenario it was trained
// on, and Planner::save()'s state. The scenario comes along so that a reader can refuse to draw
// one field's policy over another.
std::string planner_file_text(const Planner& planner);

// Restores the planner of a planner file for `field`, made by `registry` with the preset and the
// values the file saved. Throws FileError for a file that is not a planner file,
// std::invalid_argument (the problem, without the file's name) for one trained on another
// scenario, of an unknown planner or preset, or whose values or state the planner refuses.
std::unique_ptr<Planner> read_planner_file(const std::filesystem::path& path, std::shared_ptr<const Field> field,
                                           const PlannerRegistry& registry);

}  // namespace farlab
