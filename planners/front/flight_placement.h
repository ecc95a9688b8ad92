#pragma once

#include <optional>

#include "planners/front/exact_front.h"
#include "planners/front/front_hypervolume.h"

namespace farlab {

// Where a flight stands against a field's exact front.
enum class FrontStanding {
  OnFront,    // a landing flight no front point dominates: it is one of them
  Dominated,  // a landing flight some front point dominates
  NotLanded,  // no landing flight, which the front is of: it spans no hypervolume
};

struct FlightPlacement {
  ObjectivePoint point;
  FrontStanding standing = FrontStanding::NotLanded;
  double hypervolume = 0;
  // The flight's hypervolume over the front's; none when the front spans none.
  std::optional<double> hypervolume_ratio;
};

FlightPlacement place_flight(const ExactFront& front, const FrontSpace& space, double front_volume,
                             const ObjectivePoint& point);

const char* standing_name(FrontStanding standing);

}  // namespace farlab
