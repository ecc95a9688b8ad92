#pragma once

#include <functional>
#include <memory>
#include <vector>

#include "planners/home_policy.h"
#include "planners/planner.h"

namespace farlab {

// How the learners fly a fleet (SPEC section 10): one learner of the kind per UAV, each
// learning a lone UAV's field made of its share of the PoIs (sweep_shares) on the same grid,
// parameters and fire, and flying its share as a lone UAV would. Shares split the work where
// parameter sharing (Planner::act_fleet's default) sends every UAV after the same PoI: a lone
// policy has never seen a state where another UAV took the PoI it was flying to. A UAV still
// visits any waiting PoI it flies over, and the other UAVs' cells block it as the joint step
// says; its learner sees only its own share. A UAV whose share has nothing left flies home.
class PoiSharePlanner final : public Planner {
 public:
  // Makes a lone learner of the kind on a share's field.
  using MakeLearner = std::function<std::unique_ptr<Planner>(std::shared_ptr<const Field> share,
                                                             const PlannerValues& values, std::uint64_t seed)>;

  // Precondition: field->fleet_size() > 1. UAV u's learner has the seed `seed` + u.
  PoiSharePlanner(std::shared_ptr<const Field> field, PlannerValues values, std::uint64_t seed,
                  const MakeLearner& make);

  std::string_view name() const override { return learners_.front()->name(); }
  // Trains each UAV's learner in turn, each with the whole budget of episodes and its share of
  // the seconds; progress counts the episodes of all.
  void train(const TrainingBudget& budget, const ProgressCallback& progress, std::stop_token stop) override;
  // UAV 0's action, on its share, as if it flew alone.
  Action act(const Present& present) const override;
  JointAction act_fleet(const FleetPresent& present) const override;
  CellOverlay inspect(const EpisodeState& state) const override;
  nlohmann::json save() const override;
  void load(const nlohmann::json& saved) override;
  // The shares, as PoI indices per UAV.
  nlohmann::json summary() const override;
  std::vector<std::string> extra_columns() const override { return learners_.front()->extra_columns(); }

 private:
  std::vector<std::vector<int>> shares_;
  std::vector<std::shared_ptr<const Field>> share_fields_;  // of the planner's own field
  std::vector<std::unique_ptr<Planner>> learners_;
  HomePolicy home_;  // on the fleet's field
};

}  // namespace farlab
