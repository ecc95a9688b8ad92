#include "planners/front/flight_placement.h"

#include <algorithm>

namespace farlab {

FlightPlacement place_flight(const ExactFront& front, const FrontSpace& space, double front_volume,
                             const ObjectivePoint& point) {
  FlightPlacement p;
  p.point = point;
  if (point.returned) {
    const bool dominated = std::any_of(front.points.begin(), front.points.end(),
                                       [&](const FrontPoint& f) { return dominates(f.point, point); });
    p.standing = dominated ? FrontStanding::Dominated : FrontStanding::OnFront;
    p.hypervolume = front_hypervolume(space, point);
  }
  if (front_volume > 0) p.hypervolume_ratio = p.hypervolume / front_volume;
  return p;
}

const char* standing_name(FrontStanding standing) {
  switch (standing) {
    case FrontStanding::OnFront: return "on_front";
    case FrontStanding::Dominated: return "dominated";
    case FrontStanding::NotLanded: return "not_landed";
  }
  return "";
}

}  // namespace farlab
