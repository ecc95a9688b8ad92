#include "planners/flight_paths.h"

#include "sim/grid_distances.h"

namespace farlab {

FlightPaths::FlightPaths(const Field& field) : field_(&field) {
  to_.resize(field.poi_count() + 1);
  grid_distances(field.width(), field.height(), field.closed(), field.base_index(), to_[0]);
  for (int k = 0; k < field.poi_count(); ++k)
    grid_distances(field.width(), field.height(), field.closed(), field.index(field.pois()[k].cell), to_[k + 1]);
}

Action FlightPaths::toward(int cell, int poi, const std::vector<bool>& avoid) const {
  const std::vector<int>& d = to_[poi + 1];
  std::optional<Action> fallback;
  for (int a = 0; a < 4; ++a) {
    const int next = field_->target(cell, static_cast<Action>(a));
    if (next < 0 || d[next] != d[cell] - 1) continue;
    const int there = field_->poi_at(next);
    if (there >= 0 && there != poi && avoid[there]) {
      if (!fallback) fallback = static_cast<Action>(a);
      continue;
    }
    return static_cast<Action>(a);
  }
  return *fallback;
}

}  // namespace farlab
