#pragma once

#include <optional>
#include <vector>

#include "sim/cell.h"

namespace farlab {

// What a learner offers to draw for one visited set, per cell (Field::index): the greedy
// action, none where it has none, and its value, NaN where it knows none. Either may be empty.
// Planners fill it (Planner::inspect) and render draws it, so neither knows the other.
struct CellOverlay {
  std::vector<std::optional<Action>> greedy;
  std::vector<double> value;
};

}  // namespace farlab
