#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>

#include "sim/episode.h"

namespace farlab {

// The action a flight planned before flying (the GA's evolved flight, Q-learning's polished
// route) takes in `state`: its own at the state's step while the UAV is on the plan. Off it (on
// another realisation of the fire, or a fleet's UAV that waited for another or took another's
// PoI on its way) the flight goes on from its last step on the UAV's cell having visited no PoI
// the UAV has not (others may have taken more), if `allowed()` (the actions the present allows,
// as bits) lets it; the last such step, since a flight that loops passes a cell twice and from
// its last visit only moves forward. None when no step fits.
template <class Allowed>
std::optional<Action> planned_action(std::span<const EpisodeState> states, std::span<const Action> actions,
                                     const EpisodeState& state, Allowed&& allowed) {
  const auto at = static_cast<std::size_t>(state.steps);
  if (at < actions.size() && states[at] == state) return actions[at];
  for (std::size_t k = actions.size(); k-- > 0;) {
    const EpisodeState& planned = states[k];
    if (planned.cell != state.cell || !planned.visited.minus(state.visited).empty()) continue;
    if (const std::uint8_t bits = allowed(); (bits >> static_cast<int>(actions[k])) & 1u) return actions[k];
    return std::nullopt;
  }
  return std::nullopt;
}

}  // namespace farlab
