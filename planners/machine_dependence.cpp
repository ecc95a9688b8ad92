#include "planners/machine_dependence.h"

#include <fmt/format.h>

namespace farlab {

nlohmann::ordered_json machine_dependence(const TrainingBudget& budget, bool stopped_early) {
  nlohmann::ordered_json out;
  out["same_on_any_machine"] = !stopped_early && budget.seconds <= 0;
  if (stopped_early)
    out["because"] = "training was stopped by hand: where it stopped depends on the moment and the machine's speed";
  else if (budget.seconds > 0)
    out["because"] = fmt::format(
        "a time budget of {} s can end training at another episode on a slower or busier machine; "
        "an episode budget alone does not",
        budget.seconds);
  else
    out["because"] = "an episode budget, pinned arithmetic and seeded generators (docs/reliability.md)";
  return out;
}

}  // namespace farlab
