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
  // On a field with a fleet (SPEC section 10): the planned joint flight while the fleet is on it,
  // else every UAV by act() (Planner's default).
  JointAction act_fleet(const FleetPresent& present) const override;
  bool clairvoyant() const override { return field().dynamic() && params_.forecast; }
  CellOverlay inspect(const EpisodeState& state) const override;
  nlohmann::json save() const override;
  void load(const nlohmann::json& saved) override;
  nlohmann::json summary() const override { return {{"exact", exact()}}; }

  // Whether the planned flight is proven best (false: the heuristic's, or not planned yet); on a
  // fleet, the fleet's flight.
  bool exact() const { return fleet() ? fleet_exact_ : exact_; }
  // The planned flight, from the base to the landing.
  const std::vector<Action>& route() const { return actions_; }
  // On a fleet: the planned joint flight as the simulator flies it (empty until planned).
  const FleetRecord& fleet_flight() const { return fleet_flight_; }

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
  bool fleet() const { return field().fleet_size() > 1; }
  // The fleet's joint flight (oracle_fleet.cpp), after the lone route is planned: the best of
  // the fleet's routes flown without one UAV in another's way, and of the lone flight with the
  // other UAVs landing at once.
  void plan_fleet();
  // On a dynamic field: the joint flight from `s` by timed routes, the PoIs split among the UAVs
  // flying, clear of each other's ways; `quick`: the first split tried and the greedy routes.
  std::vector<JointAction> timed_fleet_plan(const FleetState& s, bool quick) const;
  // Takes a joint flight from the start.
  void adopt_fleet(const std::vector<JointAction>& actions, bool exact);
  // The fire a timed route plans on: with forecast the realisation (clairvoyance), else the
  // fire of now.
  std::vector<int> planning_fire(const Present& present) const;
  // Whether the present is the one the planned flight expects at its step.
  bool on_plan(const Present& present) const;
  // Whether the fire of the present is the one the plan was made on: always with forecast; without,
  // the plan holds only while the fire of now is the one of this oracle's own field.
  bool fire_as_planned(const Present& present) const;
  // Off the planned flight: head for the next planned PoI still in reach, else home; on a
  // spreading fire, the first move of the earliest-PoI-first route from there.
  Action fallback(const Present& present) const;

  OracleParams params_;
  FlightPaths paths_;
  std::vector<int> poi_order_;  // PoI indices in visiting order
  std::vector<Action> actions_;
  std::vector<EpisodeState> planned_states_;  // before each planned action
  bool exact_ = false;
  FleetRecord fleet_flight_;
  bool fleet_exact_ = false;
};

}  // namespace farlab
