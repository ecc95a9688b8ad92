#pragma once

#include <optional>
#include <string_view>

#include "sim/presets.h"

namespace farlab::experiment {

// A row of the paper's Table IV: its Q-learning's means over 50 seeds, to two decimals.
struct PaperRow {
  double energy = 0;    // EC
  double safety = 0;    // SR
  double coverage = 0;  // CR
};

// The paper's numbers for a preset's configuration, if Table IV has that row.
std::optional<PaperRow> paper_table4(std::string_view preset, const Configuration& configuration);

}  // namespace farlab::experiment
