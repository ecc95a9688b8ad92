#include "planners/a2c/a2c_planner.h"
#include "planners/ddqn/ddqn_planner.h"
#include "planners/ga/ga_planner.h"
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
  registry.add({"ddqn", "Double DQN with prioritized experience replay (Algorithm 2, Eqs. 16-19, Table V)",
                DdqnPlanner::presets(),
                [](std::shared_ptr<const Field> field, std::uint64_t seed, std::string_view preset) {
                  return std::make_unique<DdqnPlanner>(std::move(field), seed, preset);
                }});
  registry.add({"a2c", "advantage actor-critic, lockstep episodes and n-step returns (Eqs. 20-21)",
                A2cPlanner::presets(),
                [](std::shared_ptr<const Field> field, std::uint64_t seed, std::string_view preset) {
                  return std::make_unique<A2cPlanner>(std::move(field), seed, preset);
                }});
  registry.add({"ga", "genetic algorithm over action sequences, the episode's reward as fitness (Sec. IV-D)",
                GaPlanner::presets(),
                [](std::shared_ptr<const Field> field, std::uint64_t seed, std::string_view preset) {
                  return std::make_unique<GaPlanner>(std::move(field), seed, preset);
                }});
  registry.add({"oracle", "full-knowledge route planner: the most PoIs that still land, least energy (the ceiling)",
                OraclePlanner::presets(),
                [](std::shared_ptr<const Field> field, std::uint64_t seed, std::string_view preset) {
                  return std::make_unique<OraclePlanner>(std::move(field), seed, preset);
                }});
}

}  // namespace farlab
