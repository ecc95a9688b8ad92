#include "planners/fleet/right_of_way.h"

#include <optional>

namespace farlab {

namespace {

// The UAV other than `u` flying on `cell`, or -1.
int holder(const FleetState& fleet, int cell, int u) {
  for (int v = 0; v < fleet.size(); ++v)
    if (v != u && fleet.uav(v).flying() && fleet.uav(v).cell == cell) return v;
  return -1;
}

// Staying where one is for a step: hovering, or on the base, where L would land, a move off the
// field, which stays at the same cost; none when the base has no edge.
std::optional<Action> wait(const FieldDefinition& field, int cell) {
  if (cell != field.base_index()) return Action::Land;
  for (const Action a : {Action::North, Action::East, Action::South, Action::West})
    if (field.target(cell, a) < 0) return a;
  return std::nullopt;
}

// Whether UAV v, off the base, can leave its cell for no other cell than `through`: fire,
// obstacles and the field's edge close every other way, so that waiting for it to move on would
// be waiting for ever if it wants `through` (seen on a spreading Forest12: UAV 1, walled in by the
// fire beside the base, waited for UAV 0's cell while UAV 0 waited for its, until the fire took
// that cell too).
bool cornered(const FleetPresent& present, const FleetState& moved, int v, int through) {
  const FieldDefinition& field = present.field();
  const int at = moved.uav(v).cell;
  if (at == field.base_index()) return false;
  const EpisodeState view = moved.view(v);
  const Present now = present.present(view);
  for (const Action a : {Action::North, Action::East, Action::South, Action::West}) {
    const int cell = field.target(at, a);
    if (cell >= 0 && cell != through && !now.blocked(cell)) return false;
  }
  return true;
}

}  // namespace

Action give_way(const FleetPresent& present, const FleetState& moved, int u, Action wanted) {
  const FieldDefinition& field = present.field();
  const int from = moved.uav(u).cell;
  const int to = field.target(from, wanted);
  if (wanted == Action::Land || to < 0 || to == field.base_index()) return wanted;
  const int v = holder(moved, to, u);
  if (v < 0) return wanted;
  // v yet to move may move on, unless cornered; v that moved there in this step most likely
  // will. v that stayed is waiting, perhaps for u's own cell: u steps aside.
  if ((v > u && !cornered(present, moved, v, from)) || moved.uav(v).cell != present.fleet().uav(v).cell)
    if (const auto stay = wait(field, from)) return *stay;
  const EpisodeState view = moved.view(u);
  const Present now = present.present(view);
  for (const Action aside : {Action::North, Action::East, Action::South, Action::West}) {
    const int cell = field.target(from, aside);
    if (cell >= 0 && !now.blocked(cell) && (cell == field.base_index() || holder(moved, cell, u) < 0)) return aside;
  }
  return wait(field, from).value_or(wanted);
}

}  // namespace farlab
