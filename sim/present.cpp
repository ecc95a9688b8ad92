#include "sim/present.h"

#include "sim/world.h"

namespace farlab {

bool Present::burning(int cell) const { return farlab::burning(*world_, *state_, cell); }

std::span<const int> Present::burning_cells() const {
  if (world_->dynamic()) return world_->fire().burning_cells(state_->tick);
  return world_->fire_sources();
}

bool Present::waiting(int poi) const { return poi_waiting(*state_, poi); }

int Present::poi_cell(int poi) const { return farlab::poi_cell(*world_, *state_, poi); }

Risk Present::risk(int poi) const { return poi_risk(*world_, *state_, poi); }

}  // namespace farlab
