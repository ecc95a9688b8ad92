#include "planners/generalist/generalist_planner.h"

#include "planners/generalist/route_beam.h"
#include "planners/planned_flight.h"
#include "planners/training_run.h"

namespace farlab {

GeneralistPlanner::GeneralistPlanner(std::shared_ptr<const Field> field, const PlannerValues& values,
                                     std::uint64_t seed)
    : Planner(std::move(field), values, seed),
      params_(generalist_parameters().params(values_)),
      model_(&shipped_generalist_model()),
      mask_(*field_, true) {
  if (field_->dynamic() || params_.replan) return;
  const EpisodeState start = start_episode(*field_);
  actions_ = plan(Present(*field_, start)).actions;
  EpisodeState s = start;
  for (Action a : actions_) {
    states_.push_back(s);
    step(*field_, s, a);
  }
}

void GeneralistPlanner::train(const TrainingBudget&, const ProgressCallback& progress, std::stop_token) {
  const TrainingRun run({}, 1, static_cast<int>(records_.size()), {});  // one flight, which a stop does not cut
  record_flight(greedy_episode(*this), run, progress);
}

OrderFlight GeneralistPlanner::plan(const Present& present) const {
  const PresentPaths paths(present);
  // Flying home at once is always a route: a flight that lands whatever the model proposes.
  OrderFlight best = fly_order(paths, {});
  for (const std::vector<int>& order : beam_routes(*model_, paths, params_.beam))
    if (OrderFlight flight = fly_order(paths, order); flight.better_than(best)) best = std::move(flight);
  return best;
}

Action GeneralistPlanner::act(const Present& present) const {
  if (!field().dynamic() && !params_.replan)
    if (const auto planned = planned_action(states_, actions_, present.state(), [&] { return mask_.bits(present); }))
      return *planned;
  const OrderFlight flight = plan(present);
  return flight.actions.empty() ? Action::Land : flight.actions.front();
}

CellOverlay GeneralistPlanner::inspect(const EpisodeState& state) const {
  return inspect_actions(field(), state, [this](const EpisodeState& there) { return act(Present(field(), there)); });
}

nlohmann::json GeneralistPlanner::save() const {
  return {{"planner", "generalist"}, {"parameters", values_.to_json()}};
}

void GeneralistPlanner::load(const nlohmann::json& saved) { check_saved(saved); }

}  // namespace farlab
