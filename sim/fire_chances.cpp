#include "sim/fire_chances.h"

#include <limits>

#include "sim/forecast.h"

namespace farlab {

FireChances fire_chances(const Forecast& forecast) {
  FireChances out;
  out.ticks = forecast.ticks();
  out.members = forecast.members();
  const int horizon = forecast.from_tick() + forecast.ticks();
  out.burning.resize(forecast.cell_count());
  for (int c = 0; c < forecast.cell_count(); ++c) out.burning[c] = forecast.p_burning(horizon, c);
  out.lost.resize(forecast.poi_count(), std::numeric_limits<double>::quiet_NaN());
  for (int p = 0; p < forecast.poi_count(); ++p)
    if (forecast.waiting(p)) out.lost[p] = forecast.p_lost(p, horizon);
  return out;
}

}  // namespace farlab
