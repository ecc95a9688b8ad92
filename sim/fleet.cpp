#include "sim/fleet.h"

#include "sim/dynamic_world.h"

namespace farlab {

namespace {

// Another flying UAV's cell blocks a move into it, except the base (SPEC section 10).
template <class World>
struct FleetWorld {
  const World& world;
  const FleetState& fleet;
  int mover;
  int base;
  bool blocked(int cell) const { return world.blocked(cell) || (cell != base && fleet.uav_at(cell, mover)); }
  int waiting_poi(int cell) const { return world.waiting_poi(cell); }
  Risk risk(int poi) const { return world.risk(poi); }
};
// Spelt out for compilers without aggregate deduction (clang before 17).
template <class World>
FleetWorld(const World&, const FleetState&, int, int) -> FleetWorld<World>;

// A UAV's own part of the episode state, into and out of the shared one.
void load(EpisodeState& s, const UavState& uav) {
  s.cell = uav.cell;
  s.steps = uav.steps;
  s.collisions = uav.collisions;
  s.visited_count = uav.visited_count;
  s.battery = uav.battery;
  s.end = uav.end;
}
void store(const EpisodeState& s, UavState& uav) {
  uav.cell = s.cell;
  uav.steps = s.steps;
  uav.collisions = s.collisions;
  uav.visited_count = s.visited_count;
  uav.battery = s.battery;
  uav.end = s.end;
}

}  // namespace

FleetState::FleetState(const Field& field, int size) : size_(size), shared_(start_episode(field)) {
  for (int u = 0; u < size; ++u) {
    uavs_[u].cell = shared_.cell;
    uavs_[u].battery = shared_.battery;
  }
}

int FleetState::flying() const {
  int n = 0;
  for (int u = 0; u < size_; ++u) n += uavs_[u].flying();
  return n;
}

bool FleetState::uav_at(int cell, int except) const {
  for (int u = 0; u < size_; ++u)
    if (u != except && uavs_[u].flying() && uavs_[u].cell == cell) return true;
  return false;
}

EpisodeState FleetState::view(int u) const {
  EpisodeState s = shared_;
  load(s, uavs_[u]);
  return s;
}

double FleetStepResult::reward() const {
  double sum = 0;
  for (int u = 0; u < kMaxFleet; ++u)
    if (took_step(u)) sum += uavs[u].reward;
  return sum;
}

// Resolves one UAV's action in the shared state, loaded with that UAV, by the code a lone UAV's
// step runs, so that a fleet of one is a lone UAV to the last bit.
struct FleetStep {
  static StepResult resolve(const Field& field, FleetState& fleet, int u, Action action) {
    EpisodeState& s = fleet.shared_;
    UavState& uav = fleet.uavs_[u];
    load(s, uav);
    const StepResult r =
        field.dynamic()
            ? detail::resolve_action(field, s, action, FleetWorld{detail::DynamicWorld{field, s}, fleet, u, field.base_index()})
            : detail::resolve_action(field, s, action, FleetWorld{detail::StaticWorld{field, s}, fleet, u, field.base_index()});
    store(s, uav);
    uav.reward += r.reward;
    return r;
  }

  static FleetStepResult run(const Field& field, FleetState& fleet, const JointAction& actions) {
    FleetStepResult out;
    for (int u = 0; u < fleet.size_; ++u) {
      if (!fleet.uavs_[u].flying()) continue;
      out.uavs[u] = resolve(field, fleet, u, actions[u]);
      out.flew |= static_cast<std::uint8_t>(1u << u);
    }
    ++fleet.steps_;
    EpisodeState& s = fleet.shared_;
    if (field.dynamic() && !fleet.done() && fleet.steps_ == (s.tick + 1) * field.tick_every()) {
      std::array<int, kMaxFleet> cells{};
      int n = 0;
      for (int u = 0; u < fleet.size_; ++u)
        if (fleet.uavs_[u].flying()) cells[n++] = fleet.uavs_[u].cell;
      fire_tick(field, s, std::span<const int>(cells.data(), n));
    }
    return out;
  }
};

StepResult resolve_uav(const Field& world, FleetState& state, int u, Action action) {
  return FleetStep::resolve(world, state, u, action);
}

FleetStepResult step(const Field& field, FleetState& state, const JointAction& actions) {
  return FleetStep::run(field, state, actions);
}

}  // namespace farlab
