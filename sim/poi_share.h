#pragma once

#include <memory>
#include <span>
#include <vector>

#include "sim/present.h"

namespace farlab {

// A lone UAV's field made of some of a field's PoIs: the same grid, base, parameters and
// realisation of the fire (the fire spreads over cells, whatever stands on them), the PoIs
// `keep` (indices, ascending) renumbered 0.. in that order, a fleet of one.
std::shared_ptr<const Field> share_field(const Field& field, std::span<const int> keep);

// One UAV's share of a fleet's PoIs, for planners that give each UAV PoIs of its own (SPEC
// section 10): the present of a UAV of the whole field, seen as a lone UAV on the share's field.
// Like Present it holds a realisation and shows only the present of it.
class PoiShare {
 public:
  // `share` is share_field(world, keep) of the world the fleet flies in.
  PoiShare(std::shared_ptr<const Field> share, std::vector<int> keep) : share_(std::move(share)), keep_(std::move(keep)) {}

  const FieldDefinition& field() const { return *share_; }
  // Its PoIs, as indices of the whole field.
  std::span<const int> pois() const { return keep_; }
  // The lone state on the share of UAV state `view` of the whole field (FleetState::view): its
  // cell, battery, steps and visits, the share's PoIs visited or lost by anyone, where they
  // stand, and N_LR among them now.
  EpisodeState state_of(const EpisodeState& view) const;
  // The present of a state state_of() gave; `state` must outlive it.
  Present present(const EpisodeState& state) const { return {*share_, state}; }

 private:
  std::shared_ptr<const Field> share_;
  std::vector<int> keep_;
};

}  // namespace farlab
