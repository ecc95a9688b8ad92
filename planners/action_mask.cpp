#include "planners/action_mask.h"

#include <bit>

#include "sim/grid_distances.h"

namespace farlab {

ActionMask::ActionMask(const FieldDefinition& field, bool enabled, bool home_when_done)
    : enabled_(enabled), home_when_done_(enabled && home_when_done), bits_(field.cell_count(), 0) {
  for (int cell = 0; cell < field.cell_count(); ++cell) {
    for (Action a : kAllActions) {
      bool helps = true;
      if (enabled) {
        if (a == Action::Land) {
          helps = cell == field.base_index();
        } else {
          const int to = field.target(cell, a);
          helps = to >= 0 && !field.blocked(to);
        }
      }
      if (helps) bits_[cell] |= static_cast<std::uint8_t>(1u << static_cast<int>(a));
    }
    // A free cell walled in by fire, obstacles and the edge is never reached, but inspect() and
    // callers asking about any state still need an action there: L (a hover).
    if (bits_[cell] == 0) bits_[cell] = static_cast<std::uint8_t>(1u << static_cast<int>(Action::Land));
  }
  if (!home_when_done_) return;
  std::vector<int> home;
  grid_distances(field.width(), field.height(), field.closed(), field.base_index(), home);
  homeward_.assign(field.cell_count(), 0);
  for (int cell = 0; cell < field.cell_count(); ++cell) {
    if (cell == field.base_index()) homeward_[cell] = static_cast<std::uint8_t>(1u << static_cast<int>(Action::Land));
    for (Action a : kAllActions) {
      const int to = a == Action::Land ? -1 : field.target(cell, a);
      if (to >= 0 && home[cell] > 0 && home[to] == home[cell] - 1)
        homeward_[cell] |= static_cast<std::uint8_t>(1u << static_cast<int>(a));
    }
  }
}

std::uint8_t ActionMask::bits(const Present& present) const {
  const EpisodeState& state = present.state();
  const std::uint8_t allowed = bits(present, state.cell);
  if (!home_when_done_ || state.visited_count + state.lost_count < present.field().poi_count()) return allowed;
  const std::uint8_t home = static_cast<std::uint8_t>(allowed & homeward_[state.cell]);
  return home != 0 ? home : allowed;
}

int ActionMask::count(int cell) const { return std::popcount(static_cast<unsigned>(bits_[cell])); }

std::uint8_t ActionMask::bits(const Present& present, int cell) const {
  std::uint8_t allowed = bits_[cell];
  const FieldDefinition& field = present.field();
  if (!enabled_ || !field.dynamic()) return allowed;
  for (Action a : kAllActions) {
    const int to = a == Action::Land ? -1 : field.target(cell, a);
    if (to >= 0 && present.burning(to)) allowed &= static_cast<std::uint8_t>(~(1u << static_cast<int>(a)));
  }
  return allowed != 0 ? allowed : static_cast<std::uint8_t>(1u << static_cast<int>(Action::Land));
}

Action random_allowed_action(const ActionMask& mask, int cell, Rng& rng) {
  return random_allowed_action(mask.bits(cell), rng);
}

Action random_allowed_action(std::uint8_t allowed, Rng& rng) {
  auto k = static_cast<int>(rng.below(static_cast<std::uint64_t>(std::popcount(static_cast<unsigned>(allowed)))));
  for (int a = 0; a < kActionCount; ++a)
    if (((allowed >> a) & 1u) && k-- == 0) return static_cast<Action>(a);
  return Action::Land;  // unreachable: the bits are set
}

}  // namespace farlab
