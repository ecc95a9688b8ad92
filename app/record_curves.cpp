#include "app/record_curves.h"

#include <cmath>

namespace farlab::app {

namespace {

// The columns of training_curves_csv (planners/training_curves.h), in its order.
constexpr const char* kStandardColumns[] = {"episode", "steps",      "collisions", "reward",     "visited",
                                            "epsilon", "reward_end", "reward_poi", "reward_col", "reward_pow"};

}  // namespace

void RecordCurves::reset(std::span<const std::string> extra_columns) {
  table_ = {};
  for (const char* name : kStandardColumns) table_.names.emplace_back(name);
  table_.names.insert(table_.names.end(), extra_columns.begin(), extra_columns.end());
  table_.columns.assign(table_.names.size(), {});
}

void RecordCurves::append(std::span<const TrainingRecord> records) {
  if (table_.names.empty()) reset({});
  const std::size_t extras = table_.names.size() - std::size(kStandardColumns);
  for (const TrainingRecord& r : records) {
    const double standard[] = {static_cast<double>(r.episode),
                               static_cast<double>(r.steps),
                               static_cast<double>(r.collisions),
                               r.reward,
                               static_cast<double>(r.visited),
                               r.epsilon,
                               r.reward_parts.end,
                               r.reward_parts.poi,
                               r.reward_parts.col,
                               r.reward_parts.pow};
    std::size_t c = 0;
    for (double v : standard) table_.columns[c++].push_back(v);
    for (std::size_t e = 0; e < extras; ++e) {
      table_.columns[c++].push_back(e < r.extra.size() ? r.extra[e] : std::nan(""));
    }
  }
}

render::CurveTable RecordCurves::preview(std::size_t max_rows) const {
  const std::size_t n = rows();
  if (n <= max_rows || max_rows < 2) return table_;
  const std::size_t stride = (n - 1 + max_rows - 2) / (max_rows - 1);
  render::CurveTable out;
  out.names = table_.names;
  out.episodes_per_row = static_cast<int>(stride);
  out.columns.resize(table_.columns.size());
  for (std::size_t c = 0; c < table_.columns.size(); ++c) {
    std::vector<double>& column = out.columns[c];
    for (std::size_t i = 0; i < n; i += stride) column.push_back(table_.columns[c][i]);
    if ((n - 1) % stride != 0) column.push_back(table_.columns[c][n - 1]);
  }
  return out;
}

}  // namespace farlab::app
