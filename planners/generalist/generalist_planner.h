#pragma once

#include <memory>

#include "planners/action_mask.h"
#include "planners/generalist/generalist_model.h"
#include "planners/generalist/generalist_params.h"
#include "planners/generalist/order_flight.h"
#include "planners/planner.h"

namespace farlab {

// One trained policy for any field (issue 24, docs/generalist.md): the model shipped in
// assets/models/ scores each candidate next PoI from features that mean the same on every
// field, a beam search over its log-probabilities proposes routes, and each route is flown by
// the environment and the best kept by the oracle's order. Nothing is trained on the field: it
// plans as soon as it is made. On a static field it plans once from the start and replays that
// flight (resuming it off plan, or planning again from the present where it cannot); on a
// spreading fire it plans again from every present on the fire of the moment, and the way-home
// shield guards its flights.
class GeneralistPlanner final : public Planner {
 public:
  // `values` of generalist_parameters(); the model is the shipped one (shipped_generalist_model).
  GeneralistPlanner(std::shared_ptr<const Field> field, const PlannerValues& values, std::uint64_t seed);

  std::string_view name() const override { return "generalist"; }
  // Flies the field once, to record it: nothing is learnt on the field.
  void train(const TrainingBudget& budget, const ProgressCallback& progress, std::stop_token stop) override;
  Action act(const Present& present) const override;
  CellOverlay inspect(const EpisodeState& state) const override;
  nlohmann::json save() const override;
  void load(const nlohmann::json& saved) override;

  // The best flight from `present` of the routes the beam proposes.
  OrderFlight plan(const Present& present) const;

 private:
  GeneralistParams params_;
  const GeneralistModel* model_;
  ActionMask mask_;
  // On a static field: the flight planned from the start, and the state before each action.
  std::vector<Action> actions_;
  std::vector<EpisodeState> states_;
};

}  // namespace farlab
