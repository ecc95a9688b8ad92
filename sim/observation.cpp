#include "sim/observation.h"

#include <algorithm>

#include "sim/world.h"

namespace farlab {

int observation_size(const FieldDefinition& field) { return kObservationPlanes * field.cell_count() + 1; }

void write_observation(const Present& now, std::span<float> out) {
  const FieldDefinition& field = now.field();
  const EpisodeState& state = now.state();
  const int n = field.cell_count();
  std::fill(out.begin(), out.begin() + observation_size(field), 0.0f);
  const auto plane = [&](ObservationPlane p, int cell) -> float& { return out[static_cast<int>(p) * n + cell]; };
  for (int i = 0; i < n; ++i) {
    if (now.burning(i)) plane(ObservationPlane::Fire, i) = 1;
    // A no-fly cell is as closed to a flight as an obstacle, and a learner must see it to plan round it.
    if (field.kind(i) == CellKind::Obstacle || field.kind(i) == CellKind::NoFly)
      plane(ObservationPlane::Obstacle, i) = 1;
  }
  for (int k = 0; k < field.poi_count(); ++k) {
    if (!poi_waiting(state, k)) continue;
    const Risk risk = now.risk(k);
    const ObservationPlane p = risk == Risk::High       ? ObservationPlane::UnvisitedHigh
                               : risk == Risk::Moderate ? ObservationPlane::UnvisitedModerate
                                                        : ObservationPlane::UnvisitedLow;
    plane(p, now.poi_cell(k)) = 1;
  }
  plane(ObservationPlane::Uav, state.cell) = 1;
  plane(ObservationPlane::Base, field.base_index()) = 1;
  out[kObservationPlanes * n] = static_cast<float>(std::clamp(state.battery / field.params().CE, 0.0, 1.0));
}

}  // namespace farlab
