#include "planners/oracle/oracle_planner.h"
#include "planners/qlearning/qlearning_planner.h"
#include "planners/registry.h"

namespace farlab {

void register_builtin_planners(PlannerRegistry& registry) {
  registry.add({"qlearning", "the paper's method: tabular Q-learning over (UAV cell, visited PoIs), Eq. 15",
                QLearningPlanner::presets(),
                [](std::shared_ptr<const Field> field, std::uint64_t seed, std::string_view preset) {
                  return std::make_unique<QLearningPlanner>(std::move(field), seed, preset);
                }});
  registry.add({"oracle", "full-knowledge route planner: the most PoIs that still land, least energy (the ceiling)",
                OraclePlanner::presets(),
                [](std::shared_ptr<const Field> field, std::uint64_t seed, std::string_view preset) {
                  return std::make_unique<OraclePlanner>(std::move(field), seed, preset);
                }});
}

}  // namespace farlab
