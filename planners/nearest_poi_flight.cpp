#include "planners/nearest_poi_flight.h"

#include "planners/way_home.h"
#include "sim/world.h"

namespace farlab {

NearestPoiFlight::NearestPoiFlight(const Field& field)
    : field_(&field), paths_(field), home_(field), avoid_none_(static_cast<std::size_t>(field.poi_count()), false) {}

Action NearestPoiFlight::act(const Present& now) const {
  const Field& f = *field_;
  const EpisodeState& s = now.state();
  const int waiting = waiting_count(f, s);
  int nearest = -1, nearest_steps = 0;
  for (int poi = 0; poi < f.poi_count(); ++poi) {
    if (!poi_waiting(s, poi)) continue;
    const int there = paths_.steps(s.cell, poi);
    const int back = paths_.steps(f.index(f.pois()[poi].cell), -1);
    if (there <= 0 || back < 0 || (nearest >= 0 && there >= nearest_steps)) continue;
    if (!battery_lands(f.params(), s.battery, there + back, waiting, s.steps + there + back)) continue;
    nearest = poi;
    nearest_steps = there;
  }
  return nearest >= 0 ? paths_.toward(s.cell, nearest, avoid_none_) : home_.act(now);
}

}  // namespace farlab
