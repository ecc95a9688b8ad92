#include "planners/oracle/oracle_planner.h"

#include <algorithm>
#include <stdexcept>

#include "planners/flight_letters.h"
#include "planners/oracle/around_waiting.h"
#include "planners/oracle/exact_return_route.h"
#include "planners/oracle/exact_route.h"
#include "planners/oracle/heuristic_return_route.h"
#include "planners/oracle/heuristic_route.h"
#include "planners/oracle/timed_route.h"
#include "planners/training_run.h"
#include "sim/trajectory.h"

namespace farlab {

OraclePlanner::OraclePlanner(std::shared_ptr<const Field> field, const PlannerValues& values, std::uint64_t seed)
    : Planner(std::move(field), values, seed), params_(oracle_parameters().params(values_)), paths_(*field_) {}

void OraclePlanner::train(const TrainingBudget&, const ProgressCallback& progress, std::stop_token) {
  const TrainingRun run({}, 1, static_cast<int>(records_.size()), {});  // one planning, which a stop does not cut
  if (field().dynamic() && (params_.forecast || params_.replan))
    fly_timed();
  else
    plan_static();

  if (fleet()) plan_fleet();

  const EpisodeRecord flown = replay(field(), actions_);
  record_flight(flown, run, progress);
}

void OraclePlanner::plan_static() {
  const RouteProblem problem(field());
  const bool exact = static_cast<int>(problem.candidates.size()) <= params_.exact_limit;
  // On a dynamic field this is the plan on the fire of the start, flown as it is: no ceiling.
  const bool ceiling = exact && !field().dynamic();
  const bool prio = params_.priority_first;
  Rng rng(seed_);
  if (!params_.best_return) {
    const Route route = exact ? exact_route(problem, prio) : heuristic_route(problem, prio, params_.restarts, rng);
    adopt(poi_order(problem, route), ceiling);
    return;
  }
  Route route;
  if (exact) {
    LegLengths legs(problem);
    route = exact_return_route(problem, legs, prio);
  } else {
    route = heuristic_return_route(problem, prio, params_.restarts, rng);
  }
  const std::vector<int> order = poi_order(problem, route);
  adopt_flight(route_actions_around_waiting(field(), order), ceiling);
  // Proven best only if it flies the route as planned.
  if (poi_order_ != order || static_cast<int>(actions_.size()) != route.length + 1) exact_ = false;
}

std::vector<int> OraclePlanner::poi_order(const RouteProblem& problem, const Route& route) {
  std::vector<int> order;
  for (int node : route.order) order.push_back(problem.candidates[node - 1]);
  return order;
}

void OraclePlanner::fly_timed() {
  const Field& f = field();
  const bool again = params_.replan || f.flee();  // fleeing PoIs go where the fire drives them
  const int exact_limit = std::min(params_.exact_limit, kMaxTimedExactPois);
  bool exact_all = params_.forecast && !f.flee();
  std::vector<Action> flight;
  EpisodeState s = start_episode(f);
  while (!s.done()) {
    const TimedProblem problem(Present(f, s), planning_fire(Present(f, s)));
    exact_all = exact_all && problem.candidate_count() <= exact_limit;
    const TimedRoute route = timed_route(problem, params_.priority_first, exact_limit);
    // No way home (the fire of the moment has closed it): hover, and look again.
    const std::vector<Action> plan =
        route.end >= 0 ? timed_route_actions(problem, route) : std::vector<Action>{Action::Land};
    const int tick = s.tick;
    for (Action a : plan) {
      flight.push_back(a);
      step(f, s, a);
      if (s.done() || (again && s.tick != tick)) break;
    }
  }
  // The timed routes are the most PoIs', whatever best_return says (docs/planners.md).
  adopt_flight(std::move(flight), exact_all && !params_.best_return);
}

void OraclePlanner::adopt_flight(std::vector<Action> actions, bool exact) {
  actions_ = std::move(actions);
  exact_ = exact;
  poi_order_.clear();
  planned_states_.clear();
  EpisodeState s = start_episode(field());
  for (Action a : actions_) {
    planned_states_.push_back(s);
    if (s.done()) break;
    if (const StepResult r = step(field(), s, a); r.poi >= 0) poi_order_.push_back(r.poi);
  }
}

void OraclePlanner::adopt(const std::vector<int>& poi_order, bool exact) {
  for (int poi : poi_order)
    if (poi < 0 || poi >= field().poi_count() || paths_.steps(field().base_index(), poi) < 0)
      throw std::invalid_argument("oracle: the saved route does not fit this field");
  adopt_flight(route_actions(field(), paths_, poi_order), exact);
}

std::vector<int> OraclePlanner::planning_fire(const Present& present) const {
  if (params_.forecast) {
    // The clairvoyant ceiling's privilege, and the only place it is used: the realisation of
    // its own field's fire, every tick of it.
    const std::span<const int> realisation = field().fire().arrival_ticks();
    return {realisation.begin(), realisation.end()};
  }
  return fire_of_now(present);
}

bool OraclePlanner::on_plan(const Present& present) const {
  const EpisodeState& state = present.state();
  const auto at = static_cast<std::size_t>(state.steps);
  return at < actions_.size() && planned_states_[at] == state && fire_as_planned(present);
}

bool OraclePlanner::fire_as_planned(const Present& present) const {
  if (!field().dynamic() || params_.forecast) return true;
  // Without foresight the plan was made on the presents of this oracle's own fire.
  const EpisodeState& state = present.state();
  std::vector<int> now(present.burning_cells().begin(), present.burning_cells().end());
  const std::span<const int> planned = field().fire().burning_cells(state.tick);
  std::vector<int> then(planned.begin(), planned.end());
  std::sort(now.begin(), now.end());
  std::sort(then.begin(), then.end());
  return now == then;
}

Action OraclePlanner::act(const Present& present) const {
  if (on_plan(present)) return actions_[static_cast<std::size_t>(present.state().steps)];
  return fallback(present);
}

Action OraclePlanner::fallback(const Present& present) const {
  const EpisodeState& state = present.state();
  if (field().dynamic() && (params_.forecast || params_.replan)) {
    // On the fire as this oracle sees it: the first move of a quick route from here.
    const TimedProblem problem(present, planning_fire(present));
    const TimedRoute route = greedy_timed_route(problem, params_.priority_first);
    return route.end < 0 ? Action::Land : timed_route_actions(problem, route).front();
  }
  const Field& f = field();
  const Params& p = f.params();
  std::vector<bool> avoid(f.poi_count(), false);
  for (int poi : poi_order_) {
    if (state.visited.contains(poi)) continue;
    const int there = paths_.steps(state.cell, poi), back = paths_.steps(f.index(f.pois()[poi].cell), -1);
    if (there < 0 || back < 0) continue;
    const double needed = (there + back) * p.E_base + p.alpha;
    const bool in_steps = !p.max_steps || state.steps + there + back + 1 <= *p.max_steps;
    if (state.battery - needed > kEmptyBattery && in_steps) return paths_.toward(state.cell, poi, avoid);
  }
  if (state.cell == f.base_index() || paths_.steps(state.cell, -1) < 0) return Action::Land;
  return paths_.toward(state.cell, -1, avoid);
}

CellOverlay OraclePlanner::inspect(const EpisodeState& state) const {
  return inspect_actions(field(), state,
                         [this](const EpisodeState& there) { return fallback(Present(field(), there)); });
}

nlohmann::json OraclePlanner::save() const {
  nlohmann::json saved = {{"planner", "oracle"},
                          {"parameters", values_.to_json()},
                          {"poi_order", poi_order_},
                          {"exact", exact_},
                          {"flight", flight_letters(actions_)}};
  if (fleet() && fleet_flight_.steps() > 0) {
    // One flight per UAV, from the base to its landing: the joint flight zips them.
    nlohmann::json flights = nlohmann::json::array();
    for (int u = 0; u < fleet_flight_.size(); ++u) {
      std::vector<Action> own;
      for (int k = 0; k < fleet_flight_.steps(); ++k)
        if (fleet_flight_.flew(k, u)) own.push_back(fleet_flight_.actions[k][u]);
      flights.push_back(flight_letters(own));
    }
    saved["fleet"] = {{"flights", flights}, {"exact", fleet_exact_}};
  }
  return saved;
}

void OraclePlanner::load(const nlohmann::json& saved) {
  check_saved(saved);
  // Files from before spreading fire hold the route only; its flight follows from the field.
  if (saved.contains("flight"))
    adopt_flight(flight_of(saved.at("flight"), "oracle"), saved.at("exact").get<bool>());
  else
    adopt(saved.at("poi_order").get<std::vector<int>>(), saved.at("exact").get<bool>());
  fleet_flight_ = {};
  fleet_exact_ = false;
  if (!fleet() || !saved.contains("fleet")) return;
  const nlohmann::json& flights = saved.at("fleet").at("flights");
  if (!flights.is_array() || static_cast<int>(flights.size()) != field().fleet_size())
    throw std::invalid_argument("oracle: the saved fleet's flights do not fit this field's fleet");
  std::vector<std::vector<Action>> own;
  std::size_t steps = 0;
  for (const nlohmann::json& letters : flights) {
    own.push_back(flight_of(letters, "oracle"));
    steps = std::max(steps, own.back().size());
  }
  std::vector<JointAction> joint(steps);
  for (std::size_t k = 0; k < steps; ++k) {
    joint[k].fill(Action::Land);
    for (std::size_t u = 0; u < own.size(); ++u)
      if (k < own[u].size()) joint[k][u] = own[u][k];
  }
  adopt_fleet(joint, saved.at("fleet").at("exact").get<bool>());
}

}  // namespace farlab
