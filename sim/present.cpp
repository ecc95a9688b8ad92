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

namespace {

// The world as the present sees it, for resolve_action.
struct PresentWorld {
  const Present& present;
  bool blocked(int cell) const { return present.blocked(cell); }
  int waiting_poi(int cell) const {
    for (int poi = 0; poi < present.field().poi_count(); ++poi)
      if (present.waiting(poi) && present.poi_cell(poi) == cell) return poi;
    return -1;
  }
  Risk risk(int poi) const { return present.risk(poi); }
};

}  // namespace

StepResult resolve_in_present(const Present& present, Action action, EpisodeState& state) {
  state = present.state();
  return detail::resolve_action(present.field(), state, action, PresentWorld{present});
}

}  // namespace farlab
