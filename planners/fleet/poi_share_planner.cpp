#include "planners/fleet/poi_share_planner.h"

#include "planners/fleet/right_of_way.h"
#include "planners/fleet/sweep_shares.h"
#include "planners/way_home.h"
#include "sim/poi_share.h"

namespace farlab {

namespace {

// Whether a UAV flying `action` in `now` can still land, by the shortest way home on the field's
// map after being held `held` steps, its battery counted as WayHome counts it.
bool keeps_battery_home(const Present& now, const HomePolicy& home, Action action, int held) {
  EpisodeState after;
  const StepResult r = resolve_in_present(now, action, after);
  if (r.end == EpisodeEnd::Landed) return true;
  if (r.done()) return false;
  const int steps_home = home.steps_home(after.cell);
  if (steps_home < 0) return true;  // cut off on the map: no action helps
  const int moves = steps_home + held;
  return battery_lands(now.field().params(), after.battery, moves, waiting_count(now.field(), after),
                       after.steps + moves);
}

}  // namespace

PoiSharePlanner::PoiSharePlanner(std::shared_ptr<const Field> field, PlannerValues values, std::uint64_t seed,
                                 const MakeLearner& make)
    : Planner(std::move(field), std::move(values), seed),
      shares_(sweep_shares(*field_, field_->fleet_size())),
      home_(*field_) {
  for (std::size_t u = 0; u < shares_.size(); ++u) {
    share_fields_.push_back(share_field(*field_, shares_[u]));
    learners_.push_back(make(share_fields_.back(), values_, seed_ + u));
  }
}

void PoiSharePlanner::train(const TrainingBudget& budget, const ProgressCallback& progress, std::stop_token stop) {
  const int uavs = static_cast<int>(learners_.size());
  TrainingBudget each = budget;
  each.seconds = budget.seconds / uavs;
  for (int u = 0; u < uavs && !stop.stop_requested(); ++u) {
    const std::size_t before = learners_[u]->records().size();
    learners_[u]->train(each, [&](const TrainingProgress& p) {
      if (!progress) return;
      TrainingProgress all = p;
      all.episode = u * p.total_episodes + p.episode;
      all.total_episodes = uavs * p.total_episodes;
      progress(all);
    }, stop);
    const auto& learned = learners_[u]->records();
    records_.insert(records_.end(), learned.begin() + static_cast<std::ptrdiff_t>(before), learned.end());
  }
}

Action PoiSharePlanner::act(const Present& present) const {
  const PoiShare share = present.share(shares_.front());
  const EpisodeState state = share.state_of(present.state());
  return learners_.front()->act(share.present(state));
}

JointAction PoiSharePlanner::act_fleet(const FleetPresent& present) const {
  JointAction joint{};
  FleetState moved = present.fleet();
  for (int u = 0; u < moved.size(); ++u) {
    if (!moved.uav(u).flying()) continue;
    const PoiShare share = present.share(shares_[u]);
    const EpisodeState view = moved.view(u);
    const EpisodeState state = share.state_of(view);
    // A share with nothing left to rescue (taken by others, lost to the fire) is a state its
    // learner may never have met (on the base above all, where it would wait for ever), and a
    // plan may wander after its last rescue: a GA's flight of a Forest12 share looped until the
    // battery was empty. The UAV flies home.
    const bool done = state.visited.size() + state.lost_count == share.field().poi_count();
    const Present world = present.present(view);
    joint[u] = give_way(present, moved, u, done ? home_.act(world) : learners_[u]->act(share.present(state)));
    // On a static field the shield has nothing to judge (SPEC section 11), but the battery still
    // closes a way home, and a learner in states its training never met may fly on until the
    // battery is empty (DDQN's fleets did on Forest10): held up a step by each other UAV, the
    // UAV must still reach the base after its action, or it flies home.
    if (!field_->dynamic() && !keeps_battery_home(world, home_, joint[u], moved.size() - 1))
      joint[u] = give_way(present, moved, u, home_.act(world));
    present.resolve(moved, u, joint[u]);
  }
  return joint;
}

CellOverlay PoiSharePlanner::inspect(const EpisodeState& state) const {
  const PoiShare share(share_fields_.front(), shares_.front());
  return learners_.front()->inspect(share.state_of(state));
}

nlohmann::json PoiSharePlanner::save() const {
  nlohmann::json uavs = nlohmann::json::array();
  for (const auto& learner : learners_) uavs.push_back(learner->save());
  return {{"planner", name()}, {"parameters", values_.to_json()}, {"uavs", std::move(uavs)}};
}

void PoiSharePlanner::load(const nlohmann::json& saved) {
  check_saved(saved);
  const auto& uavs = saved.at("uavs");
  if (!uavs.is_array() || uavs.size() != learners_.size())
    throw std::invalid_argument(std::string(name()) + ": saved for another fleet size");
  for (std::size_t u = 0; u < learners_.size(); ++u) learners_[u]->load(uavs[u]);
}

nlohmann::json PoiSharePlanner::summary() const { return {{"poi_shares", shares_}}; }

}  // namespace farlab
