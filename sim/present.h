#pragma once

#include <span>
#include <vector>

#include "sim/episode.h"

namespace farlab {

class PoiShare;

// What a planner without foresight may know when it acts (SPEC section 11): the field as drawn
// and the fire's model, the cells burning now, the PoIs waiting, visited and lost, where they
// stand and their classes now, the UAV's cell and battery, and the step. Never the seed, never
// a tick still to come: the realisation it is made from stays inside. Two realisations of one
// field give equal presents until the fire of the moment differs.
class Present {
 public:
  // The present of `state` on `world`; both must outlive it.
  Present(const Field& world, const EpisodeState& state) : world_(&world), state_(&state) {}

  const FieldDefinition& field() const { return *world_; }
  // The episode's state: the UAV, the PoIs visited and lost, the tick and step counts.
  const EpisodeState& state() const { return *state_; }

  // Whether a cell (FieldDefinition::index) burns now.
  bool burning(int cell) const;
  // The cells burning now: fire sources and what has spread (nothing on a static field but the sources).
  std::span<const int> burning_cells() const;
  // Whether flying into `cell` now is a collision: an obstacle, a fire source or fire of now.
  bool blocked(int cell) const { return world_->blocked(cell) || burning(cell); }
  // Whether PoI `poi` still waits: neither visited nor lost.
  bool waiting(int poi) const;
  // The cell PoI `poi` stands on now.
  int poi_cell(int poi) const;
  // The class (Eq. 3) of PoI `poi` from the fire of now.
  Risk risk(int poi) const;
  // The share `keep` (PoI indices, ascending) of the world this present is of (sim/poi_share.h).
  PoiShare share(std::vector<int> keep) const;

 private:
  const Field* world_;
  const EpisodeState* state_;
};

// The step of `action` from the present, resolved on the fire and the PoIs of now (SPEC
// section 2) without the tick that may follow it: exact, as a step's tick comes after its
// action, and all of it a planner without foresight may know. `state` becomes the present's
// state after the action.
StepResult resolve_in_present(const Present& present, Action action, EpisodeState& state);

}  // namespace farlab
