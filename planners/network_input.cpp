#include "planners/network_input.h"

#include <algorithm>
#include <limits>

#include "sim/grid_distances.h"
#include "sim/observation.h"
#include "sim/world.h"

namespace farlab {

namespace {
constexpr int kTimeScalars = 2;
constexpr int kDistanceScalars = 2;
}  // namespace

NetworkInput::NetworkInput(const Field& field, bool distances)
    : distances_(distances),
      size_(observation_size(field) + (field.dynamic() ? kTimeScalars : 0) +
            (distances ? field.cell_count() + kDistanceScalars : 0)) {}

void distances_now(const Field& world, const EpisodeState& state, std::vector<int>& out) {
  if (!world.dynamic()) {
    grid_distances(world.width(), world.height(), world.closed(), state.cell, out);
    return;
  }
  thread_local std::vector<std::uint8_t> closed;
  closed.assign(world.closed().begin(), world.closed().end());
  for (int c = 0; c < world.cell_count(); ++c)
    if (burning(world, state, c)) closed[c] = 1;
  closed[state.cell] = 0;  // a cell igniting under the UAV does not hold it (SPEC section 7)
  grid_distances(world.width(), world.height(), closed, state.cell, out);
}

void NetworkInput::write(const Field& world, const EpisodeState& state, std::span<float> out) const {
  const int planes = observation_size(world);
  write_observation(world, state, out.first(static_cast<std::size_t>(planes)));
  int at = planes;
  const Params& p = world.params();
  if (world.dynamic()) {
    const double battery_steps = p.CE / p.E_base;
    out[at++] = static_cast<float>(std::min(1.0, state.steps / battery_steps));
    out[at++] = static_cast<float>(state.steps % world.tick_every()) / static_cast<float>(world.tick_every());
  }
  if (!distances_) return;
  thread_local std::vector<int> d;
  distances_now(world, state, d);
  const int n = world.cell_count();
  std::span<float> plane = out.subspan(static_cast<std::size_t>(at), static_cast<std::size_t>(n));
  std::fill(plane.begin(), plane.end(), 0.0f);
  int nearest = std::numeric_limits<int>::max();
  for (int k = 0; k < world.poi_count(); ++k) {
    if (!poi_waiting(state, k)) continue;
    const int cell = poi_cell(world, state, k);
    if (d[cell] < 0) continue;
    plane[cell] = 1.0f / (1.0f + static_cast<float>(d[cell]));
    nearest = std::min(nearest, d[cell]);
  }
  at += n;
  out[at++] = nearest == std::numeric_limits<int>::max() ? 0.0f : 1.0f / (1.0f + static_cast<float>(nearest));
  const int home = d[world.base_index()];
  const double need = home < 0 ? 1.0 : home * p.E_base / std::max(state.battery, 1e-9);
  out[at] = static_cast<float>(std::min(1.0, need));
}

}  // namespace farlab
