#include "planners/planner.h"

#include <limits>

namespace farlab {

std::vector<Action> greedy_actions(const Planner& planner) {
  // Every step costs E_base > 0, so the battery ends any greedy episode, however it loops.
  const Field& field = planner.field();
  std::vector<Action> actions;
  EpisodeState state = start_episode(field);
  while (!state.done()) {
    actions.push_back(planner.act(state));
    step(field, state, actions.back());
  }
  return actions;
}

CellOverlay inspect_actions(const Field& field, const EpisodeState& state,
                            const std::function<Action(const EpisodeState&)>& act) {
  CellOverlay out;
  out.greedy.resize(field.cell_count());
  out.value.assign(field.cell_count(), std::numeric_limits<double>::quiet_NaN());
  for (int cell = 0; cell < field.cell_count(); ++cell) {
    if (field.blocked(cell)) continue;
    EpisodeState there = state;
    there.cell = cell;
    out.greedy[cell] = act(there);
  }
  return out;
}

}  // namespace farlab
