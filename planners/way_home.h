#pragma once

#include <vector>

#include "sim/forecast.h"

namespace farlab {

// Whether a flight whose last move is its episode's step `last`, `moves` after leaving a state
// with `battery`, still lands with `waiting` PoIs out, counted conservatively: each move may visit
// one (alpha) while any waits. The landing may use the last of the battery (SPEC section 2).
bool battery_lands(const Params& p, double battery, int moves, int waiting, int last);
// The PoIs still waiting in `state`: the visits a flight from it may still pay alpha for.
int waiting_count(const FieldDefinition& field, const EpisodeState& state);

// In how many of a forecast's members an action keeps a way home, and how soon those flights land.
struct WayHomeCount {
  int holds = 0;
  long landing_steps = 0;  // summed over the members in which it holds
};

// The way home after each action from one present (SPEC section 11), judged on each member of a
// forecast from that present: from the cell the action leads to, a flight that reaches the base
// and lands without entering a cell burning in that member, before the battery is empty. The
// earliest such flight is found by a breadth-first search on the time-expanded grid (blocking
// only grows and hovering is safe, so the first arrival at a cell is the one to keep). Its
// battery is counted conservatively: E_base per step, and alpha on every step that could visit
// a PoI (at most one per waiting PoI), landing a step too and allowed to use the last of it.
class WayHome {
 public:
  // Both must outlive it; the forecast is from `present`, with at least the ticks its battery
  // reaches. `held`: the steps the UAV may be held where an action leaves it before it can fly
  // home (another UAV of its fleet in the way: a right of way costs the one who gives way a step).
  WayHome(const Present& present, const Forecast& forecast, int held = 0);

  // Whether `action` keeps a way home in all members but at most `closed` of them; it stops
  // reading members as soon as either is certain.
  bool keeps(Action action, int closed) const;
  // Every member read.
  WayHomeCount count(Action action) const;

  // The last move of any flight from the present that may still land: the forecast's horizon
  // must cover the tick of that move.
  static int last_move(const Present& present);

 private:
  // What the action leaves: landed already, lost, or a UAV still flying from `cell` after `steps` steps.
  struct After {
    bool landed = false;
    bool lost = false;
    int cell = 0;
    int steps = 0;
    int last_move = 0;  // the most steps at a flight's last move that still lands
  };
  After after(Action action) const;
  // The episode's step at which the earliest flight home from `from` lands in `member`, or -1.
  int landing_step(const After& from, int member) const;

  const Present* present_;
  const Forecast* forecast_;
  int held_;
  // The search's scratch: per cell the stamp of the search that reached it.
  mutable std::vector<unsigned> reached_;
  mutable unsigned stamp_ = 0;
  mutable std::vector<int> layer_, next_;
};

}  // namespace farlab
