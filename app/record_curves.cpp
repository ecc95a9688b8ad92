#include "app/record_curves.h"

#include "planners/training_curves.h"

namespace farlab::app {

void RecordCurves::reset(std::span<const std::string> extra_columns) {
  table_ = {};
  table_.names = training_curve_columns(extra_columns);
  table_.columns.assign(table_.names.size(), {});
  extra_columns_ = extra_columns.size();
}

void RecordCurves::append(std::span<const TrainingRecord> records) {
  if (table_.names.empty()) reset({});
  for (const TrainingRecord& r : records) {
    const std::vector<double> row = training_curve_row(r, extra_columns_);
    for (std::size_t c = 0; c < row.size(); ++c) table_.columns[c].push_back(row[c]);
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
