#pragma once

#include <memory>

#include "planners/mpc/mpc_params.h"
#include "planners/oracle/timed_problem.h"
#include "planners/planner.h"
#include "sim/forecast.h"

namespace farlab {

// A planner without foresight (SPEC section 11) that plans on a forecast: at every step it draws
// a forecast of the fire from the present and turns it into chance-constrained fires (each cell
// burning from the tick by which a share of the members burn it). It plans the timed route that
// rescues the most PoIs and lands on the fire of `route_risk`, and takes its first action if a
// way home stays open after it on the cautious fire of `risk`; else the first action of the
// route planned on the cautious fire (by default the two fires are one). Needs no training.
class MpcPlanner final : public Planner {
 public:
  // `values` of mpc_parameters().
  MpcPlanner(std::shared_ptr<const Field> field, const PlannerValues& values, std::uint64_t seed);

  std::string_view name() const override { return "mpc"; }
  // Flies the field once, to record it: there is nothing to learn.
  void train(const TrainingBudget& budget, const ProgressCallback& progress, std::stop_token stop) override;
  Action act(const Present& present) const override;
  CellOverlay inspect(const EpisodeState& state) const override;
  nlohmann::json save() const override;
  void load(const nlohmann::json& saved) override;

  // The forecast a decision in `present` plans on: over the ticks the battery can still reach,
  // seeded by the planner's seed and the present's tick. Precondition: a dynamic field.
  Forecast forecast(const Present& present) const;

 private:
  MpcParams params_;
};

}  // namespace farlab
