#pragma once

#include <span>
#include <string>

#include "planners/planner.h"

namespace farlab {

// Training records as CSV, one row per episode: episode, steps, collisions, reward, visited,
// epsilon, then the reward parts (reward_end, reward_poi, reward_col, reward_pow), then the
// planner's own columns. Reals are written so they read back exactly; NaN as an empty cell.
std::string training_curves_csv(std::span<const TrainingRecord> records, std::span<const std::string> extra_columns);

}  // namespace farlab
