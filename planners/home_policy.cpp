#include "planners/home_policy.h"

#include "sim/grid_distances.h"
#include "sim/world.h"

namespace farlab {

namespace {

constexpr Action kMoves[] = {Action::North, Action::East, Action::South, Action::West};

// A first move of a shortest path home on the fire of the moment, or L (a hover) if the fire cuts
// the UAV off: the search is made only when the fire blocks the way home the field's map gives.
Action around_the_fire(const Present& now) {
  const FieldDefinition& f = now.field();
  const int here = now.state().cell;
  std::vector<std::uint8_t> closed(f.closed().begin(), f.closed().end());
  for (int c : now.burning_cells()) closed[c] = 1;
  std::vector<int> home;
  grid_distances(f.width(), f.height(), closed, f.base_index(), home);
  if (home[here] <= 0) return Action::Land;
  for (Action a : kMoves)
    if (const int to = f.target(here, a); to >= 0 && home[to] == home[here] - 1) return a;
  return Action::Land;  // unreachable: a cell at distance d > 0 has a neighbour at d - 1
}

}  // namespace

HomePolicy::HomePolicy(const FieldDefinition& field) : field_(&field) {
  grid_distances(field.width(), field.height(), field.closed(), field.base_index(), home_);
}

Action HomePolicy::act(const Present& now) const {
  const FieldDefinition& f = *field_;
  const EpisodeState& state = now.state();
  const auto open = [&](int to) { return to >= 0 && !now.blocked(to); };
  for (Action a : kMoves) {
    const int to = f.target(state.cell, a);
    if (!open(to)) continue;
    const int poi = f.poi_at(to);
    if (poi >= 0 && poi_waiting(state, poi)) return a;
  }
  if (state.cell == f.base_index() || home_[state.cell] < 0) return Action::Land;
  for (Action a : kMoves) {
    const int to = f.target(state.cell, a);
    if (open(to) && home_[to] == home_[state.cell] - 1) return a;
  }
  return around_the_fire(now);
}

}  // namespace farlab
