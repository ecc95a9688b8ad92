#pragma once

#include <vector>

#include "sim/present.h"

namespace farlab {

// A route problem on a dynamic field from the present of an episode (SPEC section 7): the PoIs
// waiting then, where they stand and their classes now, and a fire to plan on, given as the tick
// at which each cell ignites: the realisation's (the clairvoyant oracle), the fire of now frozen
// (fire_of_now: a crew without a forecast), or what a forecast makes of the future (mpc). A PoI
// is lost when its cell ignites, as entering a burning cell is a collision.
class TimedProblem {
 public:
  // Which waiting PoIs are candidates: those a route that lands could take (a route search
  // needs no others), or every waiting one (to fly a given order, which may take a PoI it
  // cannot come home from).
  enum class Candidates { Landing, Waiting };

  // With `only`, the candidates are among its PoIs, and the other waiting PoIs are never entered:
  // one UAV's part of a fleet's plan.
  TimedProblem(const Present& from, std::vector<int> ignition_ticks, Candidates candidates = Candidates::Landing,
               const PoiSet* only = nullptr);

  const FieldDefinition& field() const { return *field_; }
  const EpisodeState& start() const { return start_; }
  // Candidates are the waiting PoIs a route that lands could take: reachable, and home again
  // (or, with Candidates::Waiting, every waiting PoI).
  int candidate_count() const { return static_cast<int>(cells_.size()); }
  int candidate_cell(int k) const { return cells_[k]; }
  int candidate_poi(int k) const { return pois_[k]; }  // the PoI's index
  Risk candidate_risk(int k) const { return risk_[k]; }

  // Whether a move into `cell` made after `steps` steps of the episode is a collision.
  bool blocks(int cell, int steps) const;
  // Whether a flight whose last move is its `steps`-th step of the episode, with `visits`
  // visits since the start, still lands (the landing may use the last of the battery).
  bool lands(int steps, int visits) const;

  // Earliest arrival (the episode's steps) from `cell` after `steps` steps at every cell; -1
  // where no flight that can still land arrives. The flight never enters a waiting PoI that is
  // no candidate, and enters a candidate outside `routed` (by candidate) only as its last cell:
  // a visit is a route's choice. With `from_cell`, the cell each arrival came from (a
  // shortest flight; moves N, E, S, W in that order of preference).
  void earliest(int cell, int steps, const PoiSet& routed, std::vector<int>& arrival,
                std::vector<int>* from_cell = nullptr) const;
  // Earliest arrival flying through every waiting PoI as if it were not there: a bound no
  // route beats, as a visit costs no time.
  void earliest_through(int cell, int steps, std::vector<int>& arrival) const;

  // The flight from `cell` after `steps` steps to `target` as earliest() finds it.
  // Precondition: earliest() reaches `target`.
  std::vector<Action> leg(int cell, int steps, const PoiSet& routed, int target) const;

 private:
  static constexpr int kOtherPoi = -2;

  void search(int cell, int steps, const PoiSet* routed, std::vector<int>& arrival, std::vector<int>* from_cell) const;

  const FieldDefinition* field_;
  EpisodeState start_;
  std::vector<int> ignition_;
  std::vector<int> cells_;
  std::vector<int> pois_;
  std::vector<Risk> risk_;
  std::vector<int> node_at_;  // per cell: candidate k, kOtherPoi for another waiting PoI, or -1
  int last_move_ = 0;         // the most steps an episode may have flown at its last move
};

// The fire of the present as it burns now, never spreading: a plan of a crew without a forecast.
std::vector<int> fire_of_now(const Present& present);

// A timed route: candidates in visiting order, and the episode's steps at the last move home
// (-1: no way home at all).
struct TimedRoute {
  std::vector<int> order;
  int end = -1;
  // More PoIs, then home sooner; any way home beats none.
  bool better_than(const TimedRoute& other) const {
    if ((end < 0) != (other.end < 0)) return end >= 0;
    if (order.size() != other.order.size()) return order.size() > other.order.size();
    return end < other.end;
  }
};

// The flight of a timed route from the problem's start: the legs, then L on the base.
// Precondition: route.end >= 0.
std::vector<Action> timed_route_actions(const TimedProblem& problem, const TimedRoute& route);

}  // namespace farlab
