#include "planners/ga/home_policy.h"

#include "sim/grid_distances.h"
#include "sim/world.h"

namespace farlab {

namespace {

constexpr Action kMoves[] = {Action::North, Action::East, Action::South, Action::West};

// A first move of a shortest path home on the fire of the moment, or L (a hover) if the fire cuts
// the UAV off: the search is made only when the fire blocks the way home the field's map gives.
Action around_the_fire(const Field& fire, const EpisodeState& state) {
  std::vector<std::uint8_t> closed(fire.closed().begin(), fire.closed().end());
  for (int c = 0; c < fire.cell_count(); ++c)
    if (burning(fire, state, c)) closed[c] = 1;
  std::vector<int> home;
  grid_distances(fire.width(), fire.height(), closed, fire.base_index(), home);
  if (home[state.cell] <= 0) return Action::Land;
  for (Action a : kMoves)
    if (const int to = fire.target(state.cell, a); to >= 0 && home[to] == home[state.cell] - 1) return a;
  return Action::Land;  // unreachable: a cell at distance d > 0 has a neighbour at d - 1
}

}  // namespace

HomePolicy::HomePolicy(const Field& field) : field_(&field) {
  grid_distances(field.width(), field.height(), field.closed(), field.base_index(), home_);
}

Action HomePolicy::act(const EpisodeState& state, const Field& fire) const {
  const Field& f = *field_;
  const auto open = [&](int to) { return to >= 0 && !f.blocked(to) && !burning(fire, state, to); };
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
  return around_the_fire(fire, state);
}

}  // namespace farlab
