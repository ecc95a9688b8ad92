#pragma once

#include <nlohmann/json.hpp>

#include "planners/planner.h"

namespace farlab {

// Whether a training run gives the same numbers on any machine, for its manifest: it does unless
// a clock can end it, since the planners' arithmetic, generators and iteration orders are pinned
// (docs/reliability.md). A time budget or a stop asked for by hand ends training at an episode
// that depends on the machine's speed and load. {"same_on_any_machine": bool, "because": text}.
nlohmann::ordered_json machine_dependence(const TrainingBudget& budget, bool stopped_early);

}  // namespace farlab
