#include "planners/planner.h"

#include <limits>

namespace farlab {

EpisodeRecord greedy_episode(const Planner& planner) {
  // Every step costs E_base > 0, so the battery ends any greedy episode, however it loops.
  return greedy_episode(planner, planner.field());
}

std::vector<Action> greedy_actions(const Planner& planner) { return greedy_episode(planner).actions; }

EpisodeRecord greedy_episode(const Planner& planner, const Field& world) {
  return fly(world, [&](const EpisodeState& state) { return planner.act(Present(world, state)); });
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
