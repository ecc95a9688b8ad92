#pragma once

#include <algorithm>
#include <cstdint>
#include <span>
#include <vector>

#include "sim/field.h"
#include "sim/poi_set.h"

namespace farlab {

// What one step did (SPEC section 2).
enum class StepEvent : std::uint8_t {
  Blind,       // moved into a free cell or the base holding no unvisited PoI
  OutOfField,  // tried to leave the field; stayed
  Collision,   // tried to enter fire or an obstacle; stayed
  Visit,       // entered a cell with an unvisited PoI
  Landed,      // L on the base
  Hover,       // L anywhere else
};

// Why an episode ended, or Running.
enum class EpisodeEnd : std::uint8_t { Running, Landed, BatteryExhausted, StepCap, Collision };

// The reward component (Eq. 10) a step's reward belongs to; every step earns exactly one.
enum class RewardPart : std::uint8_t { End, Poi, Col, Pow };

// Everything a caller needs from one step; nobody recomputes it.
struct StepResult {
  StepEvent event = StepEvent::Blind;
  RewardPart part = RewardPart::Pow;
  double reward = 0;
  double energy = 0;  // Eq. 7: e(t)
  int poi = -1;       // the PoI visited, for Visit
  EpisodeEnd end = EpisodeEnd::Running;
  Risk risk = Risk::Low;  // the visited PoI's class at the visit, for Visit

  bool done() const { return end != EpisodeEnd::Running; }
  friend bool operator==(const StepResult&, const StepResult&) = default;
};

// The mutable state of one episode: a flat value, cheap to copy.
struct EpisodeState {
  int cell = 0;  // Field::index of the UAV
  int steps = 0;
  int collisions = 0;
  int visited_count = 0;
  int unvisited_low = 0;  // N_LR(t) of Eq. 13
  double battery = 0;     // En_T of Eq. 6
  EpisodeEnd end = EpisodeEnd::Running;
  PoiSet visited;
  // On a dynamic field (SPEC section 7): the fire is Field::fire() at `tick`.
  int tick = 0;  // fire ticks so far
  int lost_count = 0;
  PoiSet lost;  // PoIs lost to the fire
  // With flee: where each PoI stands now (Field::index); empty otherwise, where they stay put.
  std::vector<std::int16_t> poi_cells;

  bool done() const { return end != EpisodeEnd::Running; }
  friend bool operator==(const EpisodeState&, const EpisodeState&) = default;
};

// A battery within this of zero counts as empty: sums of E_base drift by a few ulps,
// and a battery sized for exactly k steps must run out on step k.
inline constexpr double kEmptyBattery = 1e-9;

// The UAV on the base with a full battery.
inline EpisodeState start_episode(const Field& field) {
  EpisodeState s;
  s.cell = field.base_index();
  s.unvisited_low = field.count(Risk::Low);
  s.battery = field.params().CE;
  if (field.flee())
    for (const Poi& poi : field.pois()) s.poi_cells.push_back(static_cast<std::int16_t>(field.index(poi.cell)));
  return s;
}

// Eq. 13 with phi = 1: the reward of visiting a PoI of class `risk` while `unvisited_low` LR PoIs are out.
inline double visit_reward(const Params& p, Risk risk, int unvisited_low) {
  const double n_lr = std::max(unvisited_low, p.nlr_floor);
  switch (risk) {
    case Risk::High: return 2.0 * n_lr;
    case Risk::Moderate: return n_lr;
    case Risk::Low: break;
  }
  return 0.5;
}

namespace detail {

// The world of a static field: the Field as compiled.
struct StaticWorld {
  const Field& field;
  const EpisodeState& state;
  bool blocked(int cell) const { return field.blocked(cell); }
  // The PoI waiting on a cell, or -1.
  int waiting_poi(int cell) const {
    const int poi = field.poi_at(cell);
    return poi >= 0 && !state.visited.contains(poi) ? poi : -1;
  }
  Risk risk(int poi) const { return field.pois()[poi].risk; }
};

// The action of a step resolved on the fire and PoIs as they are (SPEC section 2), counted,
// with the battery's charge; `world` says what blocks and where PoIs wait.
template <class World>
StepResult resolve_action(const FieldDefinition& field, EpisodeState& state, Action action, const World& world) {
  const Params& p = field.params();
  StepResult r;
  r.energy = p.E_base;
  if (action == Action::Land) {
    if (state.cell == field.base_index()) {
      r.event = StepEvent::Landed;
      r.part = RewardPart::End;
      r.reward = 2.0 * state.visited_count;  // Eq. 11: 2 * (P - P_v)
      r.end = EpisodeEnd::Landed;
    } else {
      r.event = StepEvent::Hover;
      r.reward = field.blind_reward();
    }
  } else if (const int to = field.target(state.cell, action); to < 0) {
    r.event = StepEvent::OutOfField;
    r.reward = field.blind_reward();
  } else if (world.blocked(to)) {
    r.event = StepEvent::Collision;
    r.part = RewardPart::Col;
    r.reward = field.collision_reward();
    r.energy += p.beta;
    ++state.collisions;
    if (p.terminate_on_collision) r.end = EpisodeEnd::Collision;
  } else {
    state.cell = to;
    const int poi = world.waiting_poi(to);
    if (poi >= 0) {
      r.event = StepEvent::Visit;
      r.part = RewardPart::Poi;
      r.poi = poi;
      r.risk = world.risk(poi);
      r.energy += p.alpha;
      r.reward = visit_reward(p, r.risk, state.unvisited_low);
      if (r.risk == Risk::Low) --state.unvisited_low;
      state.visited.insert(poi);
      ++state.visited_count;
    } else {
      r.reward = field.blind_reward();
    }
  }
  ++state.steps;
  state.battery -= r.energy;  // Eq. 6
  if (r.end == EpisodeEnd::Running) {
    if (state.battery <= kEmptyBattery)
      r.end = EpisodeEnd::BatteryExhausted;
    else if (p.max_steps && state.steps >= *p.max_steps)
      r.end = EpisodeEnd::StepCap;
  }
  state.end = r.end;
  return r;
}

}  // namespace detail

// One step on a dynamic field (SPEC section 7): the action, the end checks, then the fire's tick if due.
StepResult step_dynamic(const Field& field, EpisodeState& state, Action action);
// The fire's next tick on a dynamic field (what step_dynamic does when one is due): the fire
// spreads, PoIs on cells that ignite are lost, classes and N_LR follow, fleeing PoIs move.
void fire_tick(const Field& field, EpisodeState& state);
// The same tick with UAVs on `uav_cells`, which fleeing PoIs avoid (SPEC section 10).
void fire_tick(const Field& field, EpisodeState& state, std::span<const int> uav_cells);

// One flight step of one second (SPEC section 2; section 7 on a dynamic field). Precondition: !state.done().
inline StepResult step(const Field& field, EpisodeState& state, Action action) {
  if (field.dynamic()) return step_dynamic(field, state, action);
  return detail::resolve_action(field, state, action, detail::StaticWorld{field, state});
}

}  // namespace farlab
