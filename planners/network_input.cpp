#include "planners/network_input.h"

#include <algorithm>
#include <array>
#include <limits>

#include "sim/grid_distances.h"
#include "sim/observation.h"
#include "sim/world.h"

namespace farlab {

namespace {
constexpr int kTimeScalars = 2;
constexpr int kDistanceScalars = 2;
constexpr int kPerAction = 4;
constexpr int kActionFeatures = kPerAction * kActionCount + 4;

// What a visit is worth by class in the visit feature: Eq. 13 pays HR twice MR, LR least.
float visit_weight(Risk r) { return r == Risk::High ? 1.0f : r == Risk::Moderate ? 0.5f : 0.25f; }
}  // namespace

NetworkInput::NetworkInput(const FieldDefinition& field, NetworkInputParts parts)
    : parts_(parts),
      size_((parts.planes ? observation_size(field) : 1) + (field.dynamic() ? kTimeScalars : 0) +
            (parts.distances ? field.cell_count() + kDistanceScalars : 0) +
            (parts.action_features ? kActionFeatures : 0)) {}

void closed_now(const Present& now, std::vector<std::uint8_t>& out) {
  const FieldDefinition& field = now.field();
  const EpisodeState& state = now.state();
  out.assign(field.closed().begin(), field.closed().end());
  if (!field.dynamic()) return;
  for (int c = 0; c < field.cell_count(); ++c)
    if (now.burning(c)) out[c] = 1;
  out[state.cell] = 0;
}

void distances_now(const Present& now, std::vector<int>& out) {
  const FieldDefinition& field = now.field();
  const EpisodeState& state = now.state();
  if (!field.dynamic()) {
    grid_distances(field.width(), field.height(), field.closed(), state.cell, out);
    return;
  }
  thread_local std::vector<std::uint8_t> closed;
  closed_now(now, closed);
  grid_distances(field.width(), field.height(), closed, state.cell, out);
}

void NetworkInput::write_action_features(const Present& now, std::span<float> out) const {
  const FieldDefinition& field = now.field();
  const EpisodeState& state = now.state();
  thread_local std::vector<std::uint8_t> closed;
  thread_local std::vector<int> waiting, to_poi, to_base;
  thread_local std::vector<float> visit_at;
  closed_now(now, closed);
  waiting.clear();
  visit_at.assign(static_cast<std::size_t>(field.cell_count()), 0.0f);
  for (int k = 0; k < field.poi_count(); ++k) {
    if (!poi_waiting(state, k)) continue;
    const int cell = now.poi_cell(k);
    waiting.push_back(cell);
    visit_at[cell] = visit_weight(now.risk(k));
  }
  const int w = field.width(), h = field.height();
  grid_distances(w, h, closed, waiting, to_poi);
  grid_distances(w, h, closed, field.base_index(), to_base);
  const Params& p = field.params();
  const int here = state.cell, x = here % w, y = here / w;
  // How much closer a move gets to a target (+1, 0, -1); 0 where either end cannot reach it.
  const auto closer = [&](const std::vector<int>& d, int t) {
    return d[here] >= 0 && d[t] >= 0 ? static_cast<float>(d[here] - d[t]) : 0.0f;
  };
  for (int a = 0; a < kActionCount - 1; ++a) {
    const int tx = x + kActionDx[a], ty = y + kActionDy[a];
    const int t = ty * w + tx;
    float visit = 0, to_next = 0, to_home = 0, spare_home = -1;
    if (tx >= 0 && tx < w && ty >= 0 && ty < h && !closed[t]) {
      visit = visit_at[t];
      to_next = closer(to_poi, t);
      to_home = closer(to_base, t);
      const double after = state.battery - p.E_base - (to_poi[t] == 0 ? p.alpha : 0.0);
      // Steps to spare once t -> base is flown; landing needs only a charge left (SPEC section 2).
      const double spare = after / p.E_base - to_base[t];
      if (to_base[t] >= 0 && spare * p.E_base > kEmptyBattery)
        spare_home = static_cast<float>(1.0 / (1.0 + std::max(0.0, spare)));
    }
    const std::array<float, kPerAction> f{visit, to_next, to_home, spare_home};
    std::copy(f.begin(), f.end(), out.begin() + kPerAction * a);
  }
  const std::array<float, kPerAction> land{0, 0, 0, here == field.base_index() ? 1.0f : -1.0f};
  std::copy(land.begin(), land.end(), out.begin() + kPerAction * (kActionCount - 1));
  const auto closeness = [](int d) { return d >= 0 ? 1.0f / (1.0f + static_cast<float>(d)) : 0.0f; };
  int at = kPerAction * kActionCount;
  const auto pois = static_cast<float>(std::max(1, field.poi_count()));
  out[at++] = static_cast<float>(state.visited_count) / pois;
  out[at++] = static_cast<float>(state.unvisited_low) / pois;  // N_LR of Eq. 13
  out[at++] = closeness(to_poi[here]);
  out[at] = closeness(to_base[here]);
}

void NetworkInput::write(const Present& now, std::span<float> out) const {
  const FieldDefinition& field = now.field();
  const EpisodeState& state = now.state();
  const Params& p = field.params();
  int at = 0;
  if (parts_.planes) {
    at = observation_size(field);
    write_observation(now, out.first(static_cast<std::size_t>(at)));
  } else {
    out[at++] = static_cast<float>(std::clamp(state.battery / p.CE, 0.0, 1.0));  // the observation's last value
  }
  if (field.dynamic()) {
    const double battery_steps = p.CE / p.E_base;
    out[at++] = static_cast<float>(std::min(1.0, state.steps / battery_steps));
    out[at++] = static_cast<float>(state.steps % field.tick_every()) / static_cast<float>(field.tick_every());
  }
  if (parts_.distances) at = write_distances(now, out, at);
  if (parts_.action_features) write_action_features(now, out.subspan(static_cast<std::size_t>(at), kActionFeatures));
}

int NetworkInput::write_distances(const Present& now, std::span<float> out, int at) const {
  const FieldDefinition& field = now.field();
  const EpisodeState& state = now.state();
  const Params& p = field.params();
  thread_local std::vector<int> d;
  distances_now(now, d);
  const int n = field.cell_count();
  std::span<float> plane = out.subspan(static_cast<std::size_t>(at), static_cast<std::size_t>(n));
  std::fill(plane.begin(), plane.end(), 0.0f);
  int nearest = std::numeric_limits<int>::max();
  for (int k = 0; k < field.poi_count(); ++k) {
    if (!poi_waiting(state, k)) continue;
    const int cell = now.poi_cell(k);
    if (d[cell] < 0) continue;
    plane[cell] = 1.0f / (1.0f + static_cast<float>(d[cell]));
    nearest = std::min(nearest, d[cell]);
  }
  at += n;
  out[at++] = nearest == std::numeric_limits<int>::max() ? 0.0f : 1.0f / (1.0f + static_cast<float>(nearest));
  const int home = d[field.base_index()];
  const double need = home < 0 ? 1.0 : home * p.E_base / std::max(state.battery, 1e-9);
  out[at++] = static_cast<float>(std::min(1.0, need));
  return at;
}

}  // namespace farlab
