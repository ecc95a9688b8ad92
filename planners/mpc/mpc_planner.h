#pragma once

#include <memory>

#include "planners/mpc/member_problems.h"
#include "planners/mpc/mpc_params.h"
#include "planners/mpc/sample_average_route.h"
#include "planners/oracle/timed_problem.h"
#include "planners/planner.h"
#include "sim/forecast.h"

namespace farlab {

// A planner without foresight (SPEC section 11) that plans on a forecast, sample-average: at
// every step it draws a forecast from the present, plans candidate routes on the fires of some
// members (and on the median and chance-constrained fires), judges every prefix of every
// candidate on every member, and flies toward the first PoI of the one that rescues the most
// among those landing in at least 1 - risk of the members, by a move that keeps a way home in
// as many. Needs no training.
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
  // The route a decision in `present` flies toward, judged on `members` of `future`.
  RouteChoice choose_route(const Present& present, const Forecast& future, const MemberProblems& members) const;

 private:
  // The empty order, and the routes planned on the first route_members members' fires, the
  // median fire and the chance-constrained fire, as PoI cells, each once.
  std::vector<std::vector<int>> candidate_orders(const Present& present, const Forecast& future) const;

  MpcParams params_;
};

}  // namespace farlab
