#include "planners/planner.h"

#include "planners/way_home_shield.h"

#include <limits>

namespace farlab {

EpisodeRecord greedy_episode(const Planner& planner) {
  // Every step costs E_base > 0, so the battery ends any greedy episode, however it loops.
  return greedy_episode(planner, planner.field());
}

std::vector<Action> greedy_actions(const Planner& planner) { return greedy_episode(planner).actions; }

EpisodeRecord greedy_episode(const Planner& planner, const Field& world) {
  const WayHomeShield shield(planner, world);
  std::vector<int> shielded;
  EpisodeRecord record = fly(world, [&](const EpisodeState& state) {
    const Present present(world, state);
    const ShieldedAction a = shield.filter(present, planner.act(present));
    if (a.overrode) shielded.push_back(state.steps + 1);
    return a.action;
  });
  record.shielded = std::move(shielded);
  return record;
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
