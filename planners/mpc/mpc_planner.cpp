#include "planners/mpc/mpc_planner.h"

#include <algorithm>
#include <chrono>

#include "planners/mpc/chance_constrained_fire.h"
#include "planners/oracle/timed_route.h"
#include "sim/fire_random.h"

namespace farlab {

namespace {

// The route home alone, landing on `problem`'s fire: end -1 if there is none.
TimedRoute way_home(const TimedProblem& problem) {
  std::vector<int> arrival;
  problem.earliest(problem.start().cell, problem.start().steps, PoiSet{}, arrival);
  const int home = arrival[problem.field().base_index()];
  return {{}, home >= 0 && problem.lands(home, 0) ? home : -1};
}

// Whether, after `action` from the problem's start, a flight home still lands on its fire.
bool keeps_way_home(const TimedProblem& problem, const Present& present, Action action) {
  const FieldDefinition& f = problem.field();
  const EpisodeState& s = problem.start();
  if (action == Action::Land) return s.cell == f.base_index() || way_home(problem).end >= 0;
  const int to = f.target(s.cell, action);
  if (to < 0 || problem.blocks(to, s.steps)) return way_home(problem).end >= 0;
  int visits = 0;
  for (int poi = 0; poi < f.poi_count(); ++poi)
    if (present.waiting(poi) && present.poi_cell(poi) == to) visits = 1;
  std::vector<int> arrival;
  problem.earliest(to, s.steps + 1, PoiSet{}, arrival);
  const int home = arrival[f.base_index()];
  return home >= 0 && problem.lands(home, visits);
}

}  // namespace

MpcPlanner::MpcPlanner(std::shared_ptr<const Field> field, const PlannerValues& values, std::uint64_t seed)
    : Planner(std::move(field), values, seed), params_(mpc_parameters().params(values_)) {}

void MpcPlanner::train(const TrainingBudget&, const ProgressCallback& progress, std::stop_token) {
  const auto start = std::chrono::steady_clock::now();
  const EpisodeRecord flown = greedy_episode(*this);
  TrainingRecord r;
  r.episode = static_cast<int>(records_.size()) + 1;
  r.steps = flown.metrics.steps;
  r.collisions = flown.metrics.collisions;
  r.reward = flown.metrics.reward;
  r.reward_parts = flown.metrics.reward_parts;
  r.visited = flown.final_state.visited_count;
  records_.push_back(r);
  if (progress)
    progress({r.episode, r.episode, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(),
              &records_.back()});
}

Forecast MpcPlanner::forecast(const Present& present) const {
  const FieldDefinition& f = present.field();
  const EpisodeState& s = present.state();
  const Params& p = f.params();
  // The last step the battery (and the step cap) allows, and the ticks up to it.
  int last_step = s.steps + static_cast<int>(s.battery / p.E_base) + 1;
  if (p.max_steps) last_step = std::min(last_step, *p.max_steps);
  const int ticks = std::max(0, last_step / f.tick_every() - s.tick);
  // Seeded by the tick, not the step: between two ticks every decision sees the same members,
  // so the plans of one tick agree and the UAV does not waver between them.
  const std::uint64_t seed = mix(mix(seed_) ^ static_cast<std::uint64_t>(s.tick));
  return forecast_fire(present, {.members = params_.members, .ticks = ticks, .seed = seed});
}

Action MpcPlanner::act(const Present& present) const {
  if (!present.field().dynamic()) {
    const TimedProblem problem(present, fire_of_now(present));
    const TimedRoute route = timed_route(problem, params_.priority_first, params_.exact_limit);
    return route.end < 0 ? Action::Land : timed_route_actions(problem, route).front();
  }
  const Forecast future = forecast(present);
  const TimedProblem cautious(present, chance_constrained_fire(future, params_.risk));
  if (params_.route_risk > params_.risk) {
    const TimedProblem bold(present, chance_constrained_fire(future, params_.route_risk));
    if (const TimedRoute route = timed_route(bold, params_.priority_first, params_.exact_limit); route.end >= 0)
      if (const Action a = timed_route_actions(bold, route).front(); keeps_way_home(cautious, present, a)) return a;
  }
  if (const TimedRoute route = timed_route(cautious, params_.priority_first, params_.exact_limit); route.end >= 0)
    return timed_route_actions(cautious, route).front();
  // No route lands on the cautious fire: home alone on bolder and bolder fires, up to the one
  // that burns a cell only where every member burns it.
  for (const double bolder : {0.5, 1.0}) {
    if (bolder <= params_.risk) continue;
    const TimedProblem home(present, chance_constrained_fire(future, bolder));
    if (const TimedRoute route = way_home(home); route.end >= 0) return timed_route_actions(home, route).front();
  }
  // No way home at all: hover, safe from the fire, and look again.
  return Action::Land;
}

CellOverlay MpcPlanner::inspect(const EpisodeState& state) const {
  return inspect_actions(field(), state, [this](const EpisodeState& there) { return act(Present(field(), there)); });
}

nlohmann::json MpcPlanner::save() const { return {{"planner", "mpc"}, {"parameters", values_.to_json()}}; }

void MpcPlanner::load(const nlohmann::json& saved) { check_saved(saved); }

}  // namespace farlab
