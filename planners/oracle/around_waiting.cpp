#include "planners/oracle/around_waiting.h"

#include "sim/grid_distances.h"

namespace farlab {

std::vector<Action> route_actions_around_waiting(const Field& f, const std::vector<int>& poi_order) {
  std::vector<Action> actions;
  EpisodeState state = start_episode(f);
  std::vector<std::uint8_t> closed;
  std::vector<int> to;
  const auto fly_to = [&](int cell, int poi) {
    closed.assign(f.closed().begin(), f.closed().end());
    for (int k = 0; k < f.poi_count(); ++k)
      if (k != poi && !state.visited.contains(k)) closed[f.index(f.pois()[k].cell)] = 1;
    grid_distances(f.width(), f.height(), closed, cell, to);
    if (to[state.cell] < 0) grid_distances(f.width(), f.height(), f.closed(), cell, to);
    while (!state.done() && state.cell != cell && to[state.cell] > 0) {
      Action move = Action::Land;
      for (int a = 0; a < 4 && move == Action::Land; ++a)
        if (const int next = f.target(state.cell, static_cast<Action>(a)); next >= 0 && to[next] == to[state.cell] - 1)
          move = static_cast<Action>(a);
      actions.push_back(move);
      step(f, state, move);
    }
  };
  for (int poi : poi_order)
    if (!state.visited.contains(poi)) fly_to(f.index(f.pois()[poi].cell), poi);
  if (!state.done()) fly_to(f.base_index(), -1);
  actions.push_back(Action::Land);
  return actions;
}

}  // namespace farlab
