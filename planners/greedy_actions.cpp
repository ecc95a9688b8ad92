#include "planners/planner.h"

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

}  // namespace farlab
