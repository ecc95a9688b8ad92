#include "planners/a2c/a2c_planner.h"
#include "planners/ddqn/ddqn_planner.h"
#include "planners/fleet/poi_share_planner.h"
#include "planners/ga/ga_planner.h"
#include "planners/generalist/generalist_planner.h"
#include "planners/mpc/mpc_planner.h"
#include "planners/oracle/oracle_planner.h"
#include "planners/qlearning/qlearning_planner.h"
#include "planners/registry.h"

namespace farlab {

namespace {

// The registry entry of a planner class whose parameters are `schema`.
template <typename Made, typename Params>
PlannerInfo entry(std::string name, std::string description, const ParameterSchema<Params>& schema,
                  std::vector<PlannerPreset> presets) {
  return {std::move(name), std::move(description), schema.spec(), std::move(presets),
          [](std::shared_ptr<const Field> field, const PlannerValues& values, std::uint64_t seed) {
            return std::make_unique<Made>(std::move(field), values, seed);
          }};
}

// The same for a learner, which flies a fleet as one learner per UAV on its share of the PoIs.
template <typename Made, typename Params>
PlannerInfo learner_entry(std::string name, std::string description, const ParameterSchema<Params>& schema,
                          std::vector<PlannerPreset> presets) {
  PlannerInfo info = entry<Made>(std::move(name), std::move(description), schema, std::move(presets));
  info.make_planner = [lone = info.make_planner](std::shared_ptr<const Field> field, const PlannerValues& values,
                                                 std::uint64_t seed) -> std::unique_ptr<Planner> {
    if (field->fleet_size() == 1) return lone(std::move(field), values, seed);
    return std::make_unique<PoiSharePlanner>(std::move(field), values, seed, lone);
  };
  return info;
}

}  // namespace

void register_builtin_planners(PlannerRegistry& registry) {
  registry.add(learner_entry<QLearningPlanner>(
      "qlearning",
      "the paper's algorithm, tabular Q-learning over (UAV cell, visited PoIs), Eq. 15; "
      "tuned also searches the route after training and replays it (see its presets)",
      qlearning_parameters(), qlearning_presets()));
  registry.add(learner_entry<DdqnPlanner>("ddqn",
                                  "Double DQN with prioritized experience replay (Algorithm 2, Eqs. 16-19, Table V)",
                                  ddqn_parameters(), ddqn_presets()));
  registry.add(learner_entry<A2cPlanner>("a2c", "advantage actor-critic, lockstep episodes and n-step returns (Eqs. 20-21)",
                                 a2c_parameters(), a2c_presets()));
  registry.add(learner_entry<GaPlanner>("ga",
                                "genetic algorithm over action sequences, the episode's reward as fitness (Sec. IV-D)",
                                ga_parameters(), ga_presets()));
  registry.add(entry<OraclePlanner>(
      "oracle",
      "full-knowledge route planner: the most PoIs that still land, least energy (the ceiling); preset "
      "`return`: the landing flight of the largest return",
      oracle_parameters(), oracle_presets()));
  registry.add(entry<MpcPlanner>("mpc",
                                 "plans on a forecast of the fire from the present, replanning at every step: the "
                                 "route that rescues the most and lands on the fire of `risk` of the members",
                                 mpc_parameters(), mpc_presets()));
  PlannerInfo generalist = learner_entry<GeneralistPlanner>(
      "generalist",
      "one model trained beforehand on other fields (imitating the oracle's routes) plans any field at once: a beam "
      "search over its scores of the next PoI, every route flown and the best kept (docs/generalist.md)",
      generalist_parameters(), generalist_presets());
  generalist.plans_at_once = true;
  registry.add(std::move(generalist));
}

}  // namespace farlab
