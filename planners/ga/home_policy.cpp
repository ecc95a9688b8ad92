#include "planners/ga/home_policy.h"

#include "sim/grid_distances.h"

namespace farlab {

HomePolicy::HomePolicy(const Field& field) : field_(&field) {
  grid_distances(field.width(), field.height(), field.closed(), field.base_index(), home_);
}

Action HomePolicy::act(const EpisodeState& state) const {
  const Field& f = *field_;
  for (Action a : {Action::North, Action::East, Action::South, Action::West}) {
    const int to = f.target(state.cell, a);
    if (to < 0 || f.blocked(to)) continue;
    const int poi = f.poi_at(to);
    if (poi >= 0 && !state.visited.contains(poi)) return a;
  }
  if (state.cell == f.base_index() || home_[state.cell] < 0) return Action::Land;
  for (Action a : {Action::North, Action::East, Action::South, Action::West}) {
    const int to = f.target(state.cell, a);
    if (to >= 0 && !f.blocked(to) && home_[to] == home_[state.cell] - 1) return a;
  }
  return Action::Land;  // unreachable: a cell at distance d > 0 has a neighbour at d - 1
}

}  // namespace farlab
