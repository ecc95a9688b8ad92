#pragma once

#include "sim/world.h"

namespace farlab::detail {

// The world of a dynamic field: the fire at the state's tick, the PoIs where they stand.
struct DynamicWorld {
  const Field& field;
  const EpisodeState& state;

  bool blocked(int cell) const { return field.blocked(cell) || field.fire().burning(cell, state.tick); }
  int waiting_poi(int cell) const {
    if (!field.flee()) {
      const int poi = field.poi_at(cell);
      return poi >= 0 && poi_waiting(state, poi) ? poi : -1;
    }
    for (int poi = 0; poi < field.poi_count(); ++poi)
      if (state.poi_cells[poi] == cell) return poi_waiting(state, poi) ? poi : -1;
    return -1;
  }
  Risk risk(int poi) const { return poi_risk(field, state, poi); }
};

}  // namespace farlab::detail
