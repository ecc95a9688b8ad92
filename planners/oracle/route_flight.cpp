#include "planners/oracle/route_flight.h"

namespace farlab {

std::vector<Action> route_actions(const Field& field, const FlightPaths& paths, const std::vector<int>& poi_order) {
  std::vector<bool> avoid(field.poi_count(), true);
  for (int poi : poi_order) avoid[poi] = false;
  std::vector<Action> actions;
  EpisodeState state = start_episode(field);
  const auto fly_to = [&](int poi) {
    while (!state.done() && paths.steps(state.cell, poi) > 0) {
      actions.push_back(paths.toward(state.cell, poi, avoid));
      step(field, state, actions.back());
    }
  };
  for (int poi : poi_order) fly_to(poi);
  fly_to(-1);
  actions.push_back(Action::Land);
  return actions;
}

}  // namespace farlab
