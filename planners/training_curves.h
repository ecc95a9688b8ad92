#pragma once

#include <span>
#include <string>
#include <vector>

#include "planners/planner.h"

namespace farlab {

// The columns of the training curves (curves.csv and the window's charts), one per value of a
// TrainingRecord: episode, steps, collisions, reward, visited, epsilon, then the reward parts
// (reward_end, reward_poi, reward_col, reward_pow), then the planner's own columns.
std::vector<std::string> training_curve_columns(std::span<const std::string> extra_columns);
// One record's values in the order of training_curve_columns, NaN where the record has none.
std::vector<double> training_curve_row(const TrainingRecord& record, std::size_t extra_columns);

// Training records as CSV, one row per episode in the columns above. Reals are written so they
// read back exactly; NaN as an empty cell.
std::string training_curves_csv(std::span<const TrainingRecord> records, std::span<const std::string> extra_columns);

}  // namespace farlab
