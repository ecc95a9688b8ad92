#include "planners/way_home.h"

#include <algorithm>

#include "sim/world.h"

namespace farlab {

bool battery_lands(const Params& p, double battery, int moves, int waiting, int last) {
  if (p.max_steps && last + 1 > *p.max_steps) return false;
  return battery - (moves * p.E_base + std::min(moves, waiting) * p.alpha) > kEmptyBattery;
}

int waiting_count(const FieldDefinition& field, const EpisodeState& state) {
  int n = 0;
  for (int poi = 0; poi < field.poi_count(); ++poi) n += poi_waiting(state, poi);
  return n;
}

namespace {

// The largest step at which a flight from `state` may make its last move and still land.
int last_move_from(const FieldDefinition& field, const EpisodeState& state, int waiting) {
  int last = state.steps;
  while (battery_lands(field.params(), state.battery, last + 1 - state.steps, waiting, last + 1)) ++last;
  return last;
}

}  // namespace

WayHome::WayHome(const Present& present, const Forecast& forecast, int held)
    : present_(&present),
      forecast_(&forecast),
      held_(held),
      reached_(static_cast<std::size_t>(present.field().cell_count())) {}

int WayHome::last_move(const Present& present) { return last_move_from(present.field(), present.state(), 0); }

WayHome::After WayHome::after(Action action) const {
  const FieldDefinition& field = present_->field();
  EpisodeState s;
  const StepResult r = resolve_in_present(*present_, action, s);
  After a;
  a.landed = r.end == EpisodeEnd::Landed;
  a.lost = r.done() && !a.landed;
  a.cell = s.cell;
  // Hovering is safe, and the battery's count already takes each step held as a move.
  a.steps = s.steps + (s.cell == field.base_index() ? 0 : held_);
  a.last_move = last_move_from(field, s, waiting_count(field, s));
  return a;
}

int WayHome::landing_step(const After& from, int member) const {
  const FieldDefinition& f = present_->field();
  const int base = f.base_index();
  if (from.cell == base) return from.steps + 1;
  const std::span<const int> ignition = forecast_->ignition_ticks(member);
  const int every = f.tick_every();
  if (++stamp_ == 0) {
    std::fill(reached_.begin(), reached_.end(), 0u);
    stamp_ = 1;
  }
  reached_[from.cell] = stamp_;
  layer_.assign(1, from.cell);
  for (int t = from.steps; !layer_.empty() && t < from.last_move; ++t) {
    // The fire of tick k burns after step k * every: a move made after t steps meets tick t / every.
    const int tick = t / every;
    next_.clear();
    for (int at : layer_)
      for (Action a : {Action::North, Action::East, Action::South, Action::West}) {
        const int to = f.target(at, a);
        if (to < 0 || reached_[to] == stamp_ || f.blocked(to) || ignition[to] <= tick) continue;
        if (to == base) return t + 2;  // there at step t + 1, landed at the next
        reached_[to] = stamp_;
        next_.push_back(to);
      }
    layer_.swap(next_);
  }
  return -1;
}

bool WayHome::keeps(Action action, int closed) const {
  const int members = forecast_->members();
  if (closed >= members) return true;
  const After a = after(action);
  if (a.landed) return true;
  if (a.lost) return false;
  int holds = 0, failures = 0;
  for (int m = 0; m < members; ++m) {
    if (landing_step(a, m) >= 0) {
      if (++holds >= members - closed) return true;
    } else if (++failures > closed) {
      return false;
    }
  }
  return false;
}

WayHomeCount WayHome::count(Action action) const {
  const int members = forecast_->members();
  const After a = after(action);
  WayHomeCount c;
  if (a.landed) return {members, static_cast<long>(members) * a.steps};
  if (a.lost) return c;
  for (int m = 0; m < members; ++m)
    if (const int landing = landing_step(a, m); landing >= 0) {
      ++c.holds;
      c.landing_steps += landing;
    }
  return c;
}

}  // namespace farlab
