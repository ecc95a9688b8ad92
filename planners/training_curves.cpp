#include "planners/training_curves.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>
#include <limits>

namespace farlab {

std::vector<std::string> training_curve_columns(std::span<const std::string> extra_columns) {
  std::vector<std::string> names{"episode", "steps",      "collisions", "reward",     "visited",
                                 "epsilon", "reward_end", "reward_poi", "reward_col", "reward_pow"};
  names.insert(names.end(), extra_columns.begin(), extra_columns.end());
  return names;
}

std::vector<double> training_curve_row(const TrainingRecord& r, std::size_t extra_columns) {
  std::vector<double> row{static_cast<double>(r.episode),
                          static_cast<double>(r.steps),
                          static_cast<double>(r.collisions),
                          r.reward,
                          static_cast<double>(r.visited),
                          r.epsilon,
                          r.reward_parts.end,
                          r.reward_parts.poi,
                          r.reward_parts.col,
                          r.reward_parts.pow};
  for (std::size_t k = 0; k < extra_columns; ++k)
    row.push_back(k < r.extra.size() ? r.extra[k] : std::numeric_limits<double>::quiet_NaN());
  return row;
}

std::string training_curves_csv(std::span<const TrainingRecord> records, std::span<const std::string> extra_columns) {
  std::string out = fmt::format("{}\n", fmt::join(training_curve_columns(extra_columns), ","));
  for (const TrainingRecord& r : records) {
    const std::vector<double> row = training_curve_row(r, extra_columns.size());
    for (std::size_t c = 0; c < row.size(); ++c) {
      if (c > 0) out += ',';
      // Integers print as integers: fmt writes an integral double without a fraction.
      if (!std::isnan(row[c])) out += fmt::format("{}", row[c]);
    }
    out += '\n';
  }
  return out;
}

}  // namespace farlab
