#pragma once

#include <memory>

#include "planners/oracle/oracle_params.h"
#include "planners/oracle/route_problem.h"
#include "planners/planner.h"
#include "planners/route_flight.h"

namespace farlab {

// A full-knowledge route planner: the reference ceiling. It sees the whole field, plans the
// route that rescues the most PoIs and still lands (ties: least energy), or with best_return the
// route of the largest return (SPEC section 12), and flies it. On a
// spreading fire it plans with the fire's realisation (forecast: the clairvoyant ceiling of that
// realisation, exact without flee, and meaningful on that realisation only), or as a crew
// without a forecast on the fire of now, planning again at every fire tick (replan, priority:
// planners without foresight, SPEC section 11).
class OraclePlanner final : public Planner {
 public:
  // `values` of oracle_parameters().
  OraclePlanner(std::shared_ptr<const Field> field, const PlannerValues& values, std::uint64_t seed);

  std::string_view name() const override { return "oracle"; }
  void train(const TrainingBudget& budget, const ProgressCallback& progress, std::stop_token stop) override;
  Action act(const Present& present) const override;
  bool clairvoyant() const override { return field().dynamic() && params_.forecast; }
  CellOverlay inspect(const EpisodeState& state) const override;
  nlohmann::json save() const override;
  void load(const nlohmann::json& saved) override;
  nlohmann::json summary() const override { return {{"exact", exact_}}; }

  // Whether the planned route is proven best (false: the heuristic's, or not planned yet).
  bool exact() const { return exact_; }
  // The planned flight, from the base to the landing.
  const std::vector<Action>& route() const { return actions_; }

 private:
  // The static route on the field's fire sources (on a dynamic field: the fire of the start).
  void plan_static();
  // On a dynamic field: timed routes from the start and, with replan or flee, from each tick.
  void fly_timed();
  // The PoIs (by index) of a route's nodes.
  static std::vector<int> poi_order(const RouteProblem& problem, const Route& route);
  void adopt(const std::vector<int>& poi_order, bool exact);
  // Takes a flight from the start: its states, and the PoIs it visits in order.
  void adopt_flight(std::vector<Action> actions, bool exact);
  // The fire a timed route plans on: with forecast the realisation (clairvoyance), else the
  // fire of now.
  std::vector<int> planning_fire(const Present& present) const;
  // Whether the present is the one the planned flight expects at its step.
  bool on_plan(const Present& present) const;
  // Off the planned flight: head for the next planned PoI still in reach, else home; on a
  // spreading fire, the first move of the earliest-PoI-first route from there.
  Action fallback(const Present& present) const;

  OracleParams params_;
  FlightPaths paths_;
  std::vector<int> poi_order_;  // PoI indices in visiting order
  std::vector<Action> actions_;
  std::vector<EpisodeState> planned_states_;  // before each planned action
  bool exact_ = false;
};

}  // namespace farlab
