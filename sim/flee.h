#pragma once

#include <cstdint>

#include "sim/world.h"

namespace farlab {

// With flee, the PoIs are lost where they stand (SPEC section 7): each waiting PoI of `state`
// whose cell burns in `fire` is lost, and `on_lost(poi)` hears of it.
template <class Fire, class OnLost>
void lose_pois_on_fire(const FieldDefinition& field, const Fire& fire, EpisodeState& state, OnLost on_lost) {
  for (int poi = 0; poi < field.poi_count(); ++poi)
    if (poi_waiting(state, poi) && fire.burning(state.poi_cells[poi])) {
      state.lost.insert(poi);
      ++state.lost_count;
      on_lost(poi);
    }
}

// SPEC section 7's fleeing PoIs, after a tick: each waiting PoI of `state` in index order moves
// to the 4-neighbour farthest from the fire (N, E, S, W breaking ties) if that is strictly
// farther than where it stands; the cell must be free, not burning, not a flying UAV's
// (`uav_at(cell)`), not another PoI's. `fire` is the fire of the moment, the realisation's or a
// forecast member's: burning(cell) and fire_distance2(cell).
template <class Fire, class UavAt>
void flee(const FieldDefinition& field, const Fire& fire, EpisodeState& state, UavAt uav_at) {
  const auto taken = [&](int cell) {
    for (const std::int16_t c : state.poi_cells)
      if (c == cell) return true;
    return false;
  };
  for (int poi = 0; poi < field.poi_count(); ++poi) {
    if (!poi_waiting(state, poi)) continue;
    const int from = state.poi_cells[poi];
    int best = from;
    long farthest = fire.fire_distance2(from);
    for (const Action a : {Action::North, Action::East, Action::South, Action::West}) {
      const int to = field.target(from, a);
      if (to < 0 || field.kind(to) != CellKind::Free || fire.burning(to) || uav_at(to) || taken(to)) continue;
      if (const long d = fire.fire_distance2(to); d > farthest) {
        farthest = d;
        best = to;
      }
    }
    state.poi_cells[poi] = static_cast<std::int16_t>(best);
  }
}

// The same for a lone UAV, on the state's own cell.
template <class Fire>
void flee(const FieldDefinition& field, const Fire& fire, EpisodeState& state) {
  flee(field, fire, state, [cell = state.cell](int c) { return c == cell; });
}

}  // namespace farlab
