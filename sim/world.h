#pragma once

#include "sim/episode.h"

namespace farlab {

// What the world is at an episode state: the fire and the PoIs at that moment. On a static
// field these are the Field's own; on a dynamic one (SPEC section 7) they follow the fire's tick.

// Whether cell `cell` (Field::index) is burning.
inline bool burning(const Field& field, const EpisodeState& state, int cell) {
  return field.dynamic() ? field.fire().burning(cell, state.tick) : field.kind(cell) == CellKind::Fire;
}

// Whether PoI `poi` still waits for the UAV: neither visited nor lost.
inline bool poi_waiting(const EpisodeState& state, int poi) {
  return !state.visited.contains(poi) && !state.lost.contains(poi);
}

// The cell PoI `poi` stands on (Field::index): where it started unless it fled.
inline int poi_cell(const Field& field, const EpisodeState& state, int poi) {
  return field.flee() ? state.poi_cells[poi] : field.index(field.pois()[poi].cell);
}

// The risk class (Eq. 3) of PoI `poi` from the fire of the moment.
Risk poi_risk(const Field& field, const EpisodeState& state, int poi);

}  // namespace farlab
