#include "planners/oracle/timed_problem.h"

#include <algorithm>

#include "sim/world.h"

namespace farlab {

TimedProblem::TimedProblem(const Present& present, std::vector<int> ignition_ticks, Candidates candidates,
                           const PoiSet* only)
    : field_(&present.field()),
      start_(present.state()),
      ignition_(std::move(ignition_ticks)),
      node_at_(field_->cell_count(), -1) {
  const FieldDefinition& field = *field_;
  const EpisodeState& from = start_;
  for (last_move_ = from.steps; lands(last_move_ + 1, 0);) ++last_move_;
  std::vector<int> waiting;
  for (int poi = 0; poi < field.poi_count(); ++poi)
    if (poi_waiting(from, poi)) waiting.push_back(poi);
  std::vector<int> there, back;
  if (candidates == Candidates::Landing) earliest_through(from.cell, from.steps, there);
  // A PoI no flight through all the others can take and bring home is in no route that lands.
  const auto in_a_landing_route = [&](int cell) {
    if (there[cell] < 0) return false;
    earliest_through(cell, there[cell], back);
    const int home = back[field.base_index()];
    return home >= 0 && lands(home, 1);
  };
  for (int poi : waiting) {
    const int cell = present.poi_cell(poi);
    if (only && !only->contains(poi)) continue;
    if (candidates == Candidates::Landing && !in_a_landing_route(cell)) continue;
    cells_.push_back(cell);
    pois_.push_back(poi);
    risk_.push_back(present.risk(poi));
  }
  for (int poi : waiting) node_at_[present.poi_cell(poi)] = kOtherPoi;
  for (int k = 0; k < candidate_count(); ++k) node_at_[cells_[k]] = k;
}

bool TimedProblem::blocks(int cell, int steps) const {
  if (field_->blocked(cell)) return true;
  if (!field_->dynamic()) return false;
  // The fire of tick k burns after step k * every: a move made after `steps` steps meets tick steps / every.
  return ignition_[cell] <= steps / field_->tick_every();
}

std::vector<int> fire_of_now(const Present& present) {
  std::vector<int> ignition(static_cast<std::size_t>(present.field().cell_count()), kNeverBurns);
  for (int cell : present.burning_cells()) ignition[cell] = 0;
  return ignition;
}

bool TimedProblem::lands(int steps, int visits) const {
  const Params& p = field_->params();
  if (p.max_steps && steps + 1 > *p.max_steps) return false;
  return start_.battery - ((steps - start_.steps) * p.E_base + visits * p.alpha) > kEmptyBattery;
}

void TimedProblem::earliest(int cell, int steps, const PoiSet& routed, std::vector<int>& arrival,
                            std::vector<int>* from_cell) const {
  search(cell, steps, &routed, arrival, from_cell);
}

void TimedProblem::earliest_through(int cell, int steps, std::vector<int>& arrival) const {
  search(cell, steps, nullptr, arrival, nullptr);
}

// Without `routed`, through every PoI.
void TimedProblem::search(int cell, int steps, const PoiSet* routed, std::vector<int>& arrival,
                          std::vector<int>* from_cell) const {
  const FieldDefinition& f = *field_;
  arrival.assign(f.cell_count(), -1);
  if (from_cell) from_cell->assign(f.cell_count(), -1);
  arrival[cell] = steps;
  // Blocking only grows with time and hovering is safe, so the first arrival at a cell is the
  // one to keep: a breadth-first search on the time-expanded grid, one layer per step.
  std::vector<int> layer = {cell}, next;
  for (int t = steps; !layer.empty() && t < last_move_; ++t) {
    next.clear();
    for (int at : layer)
      for (Action a : {Action::North, Action::East, Action::South, Action::West}) {
        const int to = f.target(at, a);
        if (to < 0) continue;
        const int k = routed ? node_at_[to] : -1;
        if (arrival[to] >= 0 || k == kOtherPoi || blocks(to, t)) continue;
        arrival[to] = t + 1;
        if (from_cell) (*from_cell)[to] = at;
        if (k < 0 || routed->contains(k)) next.push_back(to);
      }
    layer.swap(next);
  }
}

std::vector<Action> TimedProblem::leg(int cell, int steps, const PoiSet& routed, int target) const {
  std::vector<int> arrival, from;
  earliest(cell, steps, routed, arrival, &from);
  std::vector<Action> actions;
  for (int at = target; at != cell; at = from[at])
    for (Action a : {Action::North, Action::East, Action::South, Action::West})
      if (field_->target(from[at], a) == at) {
        actions.push_back(a);
        break;
      }
  std::reverse(actions.begin(), actions.end());
  return actions;
}

std::vector<Action> timed_route_actions(const TimedProblem& problem, const TimedRoute& route) {
  std::vector<Action> actions;
  int cell = problem.start().cell, steps = problem.start().steps;
  PoiSet routed;
  const auto fly_to = [&](int target) {
    const std::vector<Action> leg = problem.leg(cell, steps, routed, target);
    actions.insert(actions.end(), leg.begin(), leg.end());
    steps += static_cast<int>(leg.size());
    cell = target;
  };
  for (int k : route.order) {
    fly_to(problem.candidate_cell(k));
    routed.insert(k);
  }
  fly_to(problem.field().base_index());
  actions.push_back(Action::Land);
  return actions;
}

}  // namespace farlab
