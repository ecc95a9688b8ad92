#pragma once

#include <span>
#include <string>

#include "planners/planner.h"
#include "render/curves_file.h"

namespace farlab::app {

// Training records as the curve table the renderer draws (the columns of curves.csv), grown
// record by record as training hands them over, so the window never rebuilds it.
class RecordCurves {
 public:
  // Starts an empty table with the standard columns and the planner's own.
  void reset(std::span<const std::string> extra_columns);
  void append(std::span<const TrainingRecord> records);
  const render::CurveTable& table() const { return table_; }
  std::size_t rows() const { return table_.rows(); }
  // At most `max_rows` evenly spaced rows (every k-th, the last always kept): the live view of a
  // training that grows by 300000 episodes a second, cheap enough to redraw while it runs.
  render::CurveTable preview(std::size_t max_rows) const;

 private:
  render::CurveTable table_;
  std::size_t extra_columns_ = 0;
};

}  // namespace farlab::app
