#include "planners/planner.h"

#include <fmt/format.h>

#include <stdexcept>

namespace farlab {

void Planner::check_saved(const nlohmann::json& saved) const {
  if (!saved.is_object() || saved.value("planner", "") != name())
    throw std::invalid_argument(fmt::format("{}: not a saved {} planner", name(), name()));
  PlannerValues as_saved = values_;
  as_saved.from_json(saved.at("parameters"));
  if (as_saved != values_)
    throw std::invalid_argument(fmt::format("{}: saved with other parameters than this planner's", name()));
}

}  // namespace farlab
