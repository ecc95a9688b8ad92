#pragma once

#include <vector>

#include "planners/flight_paths.h"
#include "planners/home_policy.h"

namespace farlab {

// A planned flight's way on in a state its plan has no step for, on a static field: a fleet's UAV
// whose PoIs another UAV took on its way, or that waited for one, may reach a cell with a set of
// PoIs visited that neither its plan nor its training met, and a policy there may swing between
// two cells until the battery is empty (seen on Forest12 with two UAVs). It flies a shortest path
// to the nearest waiting PoI from which the battery still brings it home, and home (HomePolicy)
// when none is left: each step brings it nearer a rescue or the base, so it cannot loop.
class NearestPoiFlight {
 public:
  // The field must outlive it.
  explicit NearestPoiFlight(const Field& field);

  Action act(const Present& now) const;

 private:
  const Field* field_;
  FlightPaths paths_;
  HomePolicy home_;
  std::vector<bool> avoid_none_;
};

}  // namespace farlab
