#pragma once

#include "sim/fleet.h"
#include "sim/poi_share.h"
#include "sim/present.h"

namespace farlab {

// What a planner without foresight may know when its fleet acts (SPEC sections 10 and 11): the
// Present of every UAV, and the joint step's resolution UAV by UAV before the tick, which needs
// no future either. The realisation stays inside as it does in Present.
class FleetPresent {
 public:
  // The present of `fleet` on `world`; both must outlive it.
  FleetPresent(const Field& world, const FleetState& fleet) : world_(&world), fleet_(&fleet) {}

  const FieldDefinition& field() const { return *world_; }
  const FleetState& fleet() const { return *fleet_; }
  // The present of a UAV's view (FleetState::view) of this fleet, or of the fleet after some of
  // its UAVs moved in this step (resolve); `view` must outlive it.
  Present present(const EpisodeState& view) const { return {*world_, view}; }
  // UAV u's action resolved on `state`, this fleet with the UAVs before u moved (resolve_uav).
  StepResult resolve(FleetState& state, int u, Action action) const { return resolve_uav(*world_, state, u, action); }
  // The share `keep` (PoI indices, ascending) of the world this fleet flies in.
  PoiShare share(std::vector<int> keep) const { return present(fleet_->shared()).share(std::move(keep)); }

 private:
  const Field* world_;
  const FleetState* fleet_;
};

}  // namespace farlab
