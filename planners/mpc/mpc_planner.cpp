#include "planners/mpc/mpc_planner.h"

#include <algorithm>

#include "planners/mpc/chance_constrained_fire.h"
#include "planners/mpc/guarded_move.h"
#include "planners/oracle/timed_route.h"
#include "planners/training_run.h"
#include "sim/fire_random.h"

namespace farlab {

MpcPlanner::MpcPlanner(std::shared_ptr<const Field> field, const PlannerValues& values, std::uint64_t seed)
    : Planner(std::move(field), values, seed), params_(mpc_parameters().params(values_)) {}

void MpcPlanner::train(const TrainingBudget&, const ProgressCallback& progress, std::stop_token) {
  const TrainingRun run({}, 1, static_cast<int>(records_.size()), {});  // one flight, which a stop does not cut
  record_flight(greedy_episode(*this), run, progress);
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

std::vector<std::vector<int>> MpcPlanner::candidate_orders(const Present& present, const Forecast& future) const {
  std::vector<std::vector<int>> orders = {{}};
  const auto add = [&](const TimedProblem& problem) {
    const TimedRoute route = timed_route(problem, params_.priority_first, params_.exact_limit);
    if (route.end < 0) return;
    std::vector<int>& cells = orders.emplace_back();
    for (int k : route.order) cells.push_back(problem.candidate_cell(k));
  };
  for (int m = 0; m < std::min(params_.route_members, future.members()); ++m) {
    const std::span<const int> fire = future.ignition_ticks(m);
    add(TimedProblem(present, std::vector<int>(fire.begin(), fire.end())));
  }
  std::vector<int> median(static_cast<std::size_t>(future.cell_count()));
  for (int cell = 0; cell < future.cell_count(); ++cell) median[cell] = future.median_ignition(cell);
  add(TimedProblem(present, std::move(median)));
  add(TimedProblem(present, chance_constrained_fire(future, params_.risk)));
  std::sort(orders.begin(), orders.end());
  orders.erase(std::unique(orders.begin(), orders.end()), orders.end());
  return orders;
}

RouteChoice MpcPlanner::choose_route(const Present& present, const Forecast& future,
                                     const MemberProblems& members) const {
  return choose_order(members, candidate_orders(present, future), params_.route_risk);
}

Action MpcPlanner::act(const Present& present) const {
  if (!present.field().dynamic()) {
    const TimedProblem problem(present, fire_of_now(present));
    const TimedRoute route = timed_route(problem, params_.priority_first, params_.exact_limit);
    return route.end < 0 ? Action::Land : timed_route_actions(problem, route).front();
  }
  const Forecast future = forecast(present);
  const MemberProblems members(present, future);
  const RouteChoice choice = choose_route(present, future, members);
  const int target = choice.order.empty() ? present.field().base_index() : choice.order.front();
  return guarded_move(present, members, target, params_.risk);
}

CellOverlay MpcPlanner::inspect(const EpisodeState& state) const {
  return inspect_actions(field(), state, [this](const EpisodeState& there) { return act(Present(field(), there)); });
}

nlohmann::json MpcPlanner::save() const { return {{"planner", "mpc"}, {"parameters", values_.to_json()}}; }

void MpcPlanner::load(const nlohmann::json& saved) { check_saved(saved); }

}  // namespace farlab
