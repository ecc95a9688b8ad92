#include <algorithm>
#include <cmath>
#include <limits>

#include "sim/episode.h"
#include "sim/flee.h"
#include "sim/dynamic_world.h"

namespace farlab {

namespace {

Risk risk_of(long fire_distance2, const Params& params) {
  const double d = fire_distance2 == kNoFire ? std::numeric_limits<double>::infinity()
                                             : std::sqrt(static_cast<double>(fire_distance2));
  return classify_risk(d, params);
}

// The realisation's fire at one tick, as flee() reads it.
struct FireAt {
  const FireTimeline& fire;
  int tick;
  bool burning(int cell) const { return fire.burning(cell, tick); }
  long fire_distance2(int cell) const { return fire.fire_distance2(cell, tick); }
};

}  // namespace

// The tick after a step: the fire spreads (compiled in the Field), PoIs on cells that ignite
// are lost, risk classes and N_LR follow the new fire, and with flee the PoIs move.
void fire_tick(const Field& field, EpisodeState& s, std::span<const int> uav_cells) {
  ++s.tick;
  if (!field.flee()) {
    s.lost = field.burnt_pois(s.tick).minus(s.visited);
    s.lost_count = s.lost.size();
    s.unvisited_low = field.low_pois(s.tick).minus(s.visited).minus(s.lost).size();
    return;
  }
  const FireAt fire{field.fire(), s.tick};
  lose_pois_on_fire(field, fire, s, [](int) {});
  flee(field, fire, s, [uav_cells](int cell) { return std::ranges::find(uav_cells, cell) != uav_cells.end(); });
  s.unvisited_low = 0;
  for (int poi = 0; poi < field.poi_count(); ++poi)
    if (poi_waiting(s, poi) && poi_risk(field, s, poi) == Risk::Low) ++s.unvisited_low;
}

void fire_tick(const Field& field, EpisodeState& s) { fire_tick(field, s, std::span<const int>(&s.cell, 1)); }

Risk poi_risk(const Field& field, const EpisodeState& state, int poi) {
  if (!field.dynamic()) return field.pois()[poi].risk;
  if (!field.flee()) return field.poi_risk(poi, state.tick);
  return risk_of(field.fire().fire_distance2(state.poi_cells[poi], state.tick), field.params());
}

StepResult step_dynamic(const Field& field, EpisodeState& state, Action action) {
  const StepResult r = detail::resolve_action(field, state, action, detail::DynamicWorld{field, state});
  // SPEC section 7's order: the action, the end checks, then the tick if one is due and the episode goes on.
  if (!state.done() && state.steps == (state.tick + 1) * field.tick_every()) fire_tick(field, state);
  return r;
}

}  // namespace farlab
