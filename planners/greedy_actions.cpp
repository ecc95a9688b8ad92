#include "planners/planner.h"

#include "planners/fleet/right_of_way.h"
#include "planners/way_home_shield.h"

#include <cstdlib>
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

JointAction Planner::act_fleet(const FleetPresent& present) const {
  JointAction joint{};
  FleetState moved = present.fleet();
  for (int u = 0; u < moved.size(); ++u) {
    if (!moved.uav(u).flying()) continue;
    const EpisodeState view = moved.view(u);
    joint[u] = give_way(present, moved, u, act(present.present(view)));
    present.resolve(moved, u, joint[u]);
  }
  return joint;
}

namespace {

// The other UAVs still flying within two moves of UAV u: each may stand in its way at the next
// step, and hold it up a step on its way home (seen on a spreading Forest10: a UAV whose one way
// home led through a cell beside the fire waited for one UAV there, then for another, and the
// fire closed it).
int near_others(const FieldDefinition& field, const FleetState& fleet, int u) {
  const Cell at = field.cell(fleet.uav(u).cell);
  int near = 0;
  for (int v = 0; v < fleet.size(); ++v) {
    if (v == u || !fleet.uav(v).flying()) continue;
    const Cell other = field.cell(fleet.uav(v).cell);
    near += std::abs(other.x - at.x) + std::abs(other.y - at.y) <= 2;
  }
  return near;
}

}  // namespace

FleetRecord greedy_fleet_episode(const Planner& planner, const Field& world) {
  const WayHomeShield shield(planner, world);
  std::vector<int> shielded;
  FleetRecord record = fly_fleet(world, [&](const FleetState& state) {
    const FleetPresent present(world, state);
    JointAction joint = planner.act_fleet(present);
    bool overrode = false;
    // In UAV order, each UAV's way home judged on the step as the UAVs before it took it, and
    // each action as the UAV flies it after giving way (the shield once sent a UAV home through a
    // cell another held: it waited instead, and the fire closed its way). Near other UAVs, a way
    // home must also hold with a step held up by each: the UAV that gives way loses that step.
    FleetState moved = state;
    for (int u = 0; u < state.size(); ++u) {
      if (!moved.uav(u).flying()) continue;
      const EpisodeState view = moved.view(u);
      const auto flown = [&](Action a) { return give_way(present, moved, u, a); };
      const ShieldedAction a = shield.filter(present.present(view), joint[u], {near_others(world, moved, u), flown});
      overrode |= a.overrode;
      // Every action gives way again: a UAV before this one may now stay where its policy left.
      joint[u] = flown(a.action);
      present.resolve(moved, u, joint[u]);
    }
    if (overrode) shielded.push_back(state.steps() + 1);
    return joint;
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
