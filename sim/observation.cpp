#include "sim/observation.h"

#include <algorithm>

namespace farlab {

int observation_size(const Field& field) { return kObservationPlanes * field.cell_count() + 1; }

void write_observation(const Field& field, const EpisodeState& state, std::span<float> out) {
  const int n = field.cell_count();
  std::fill(out.begin(), out.begin() + observation_size(field), 0.0f);
  const auto plane = [&](ObservationPlane p, int cell) -> float& { return out[static_cast<int>(p) * n + cell]; };
  for (int i = 0; i < n; ++i) {
    if (field.kind(i) == CellKind::Fire) plane(ObservationPlane::Fire, i) = 1;
    if (field.kind(i) == CellKind::Obstacle) plane(ObservationPlane::Obstacle, i) = 1;
  }
  for (int k = 0; k < field.poi_count(); ++k) {
    if (state.visited.contains(k)) continue;
    const Poi& poi = field.pois()[k];
    const ObservationPlane p = poi.risk == Risk::High       ? ObservationPlane::UnvisitedHigh
                               : poi.risk == Risk::Moderate ? ObservationPlane::UnvisitedModerate
                                                            : ObservationPlane::UnvisitedLow;
    plane(p, field.index(poi.cell)) = 1;
  }
  plane(ObservationPlane::Uav, state.cell) = 1;
  plane(ObservationPlane::Base, field.base_index()) = 1;
  out[kObservationPlanes * n] = static_cast<float>(std::clamp(state.battery / field.params().CE, 0.0, 1.0));
}

}  // namespace farlab
