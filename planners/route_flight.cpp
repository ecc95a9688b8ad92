#include "planners/route_flight.h"

namespace farlab {

std::vector<Action> route_actions(const Field& field, const FlightPaths& paths, const std::vector<int>& poi_order) {
  // Each leg steers clear of every other PoI where a shortest path can, so the flight visits the
  // PoIs in the route's order; one met on the way all the same is not flown to again.
  const std::vector<bool> avoid(field.poi_count(), true);
  std::vector<Action> actions;
  EpisodeState state = start_episode(field);
  const auto fly_to = [&](int poi) {
    while (!state.done() && paths.steps(state.cell, poi) > 0) {
      actions.push_back(paths.toward(state.cell, poi, avoid));
      step(field, state, actions.back());
    }
  };
  for (int poi : poi_order)
    if (!state.visited.contains(poi)) fly_to(poi);
  fly_to(-1);
  actions.push_back(Action::Land);
  return actions;
}

bool route_lands(const Params& p, int length, int visits) {
  if (p.max_steps && length + 1 > *p.max_steps) return false;
  return p.CE - (length * p.E_base + visits * p.alpha) > kEmptyBattery;
}

}  // namespace farlab
