#include "planners/shaping_potential.h"

#include <algorithm>
#include <limits>

#include "planners/network_input.h"
#include "sim/world.h"

namespace farlab {

double shaping_potential(const Present& now, double weight) {
  const FieldDefinition& field = now.field();
  const EpisodeState& state = now.state();
  if (weight == 0 || state.done()) return 0;
  thread_local std::vector<int> d;
  distances_now(now, d);
  int nearest = std::numeric_limits<int>::max();
  for (int k = 0; k < field.poi_count(); ++k) {
    const int to = d[now.poi_cell(k)];
    if (poi_waiting(state, k) && to >= 0) nearest = std::min(nearest, to);
  }
  if (nearest == std::numeric_limits<int>::max()) nearest = std::max(0, d[field.base_index()]);
  return weight * (state.visited_count - static_cast<double>(nearest) / field.cell_count());
}

}  // namespace farlab
