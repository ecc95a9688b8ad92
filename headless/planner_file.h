#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <string_view>

#include "planners/planner.h"

namespace farlab::headless {

// A trained planner as `train --save-planner` writes it (farlab-planner/1): the planner's name
// and preset, the scenario it was trained on, and Planner::save()'s state. The scenario comes
// along so that a reader can refuse to draw one field's policy over another.
std::string planner_file_text(const Planner& planner, std::string_view preset);

// Restores the planner of a planner file for `field`; throws UsageError naming the file when it
// was trained on another scenario or is not a planner file.
std::unique_ptr<Planner> read_planner_file(const std::filesystem::path& path, std::shared_ptr<const Field> field);

}  // namespace farlab::headless
