#include "planners/front/field_front.h"

#include <vector>

namespace farlab {

FieldFront field_front(const Field& field) {
  FieldFront f;
  f.front = exact_front(field);
  f.space = front_space(field.params(), f.front.hr_objective);
  std::vector<ObjectivePoint> points;
  for (const FrontPoint& p : f.front.points) points.push_back(p.point);
  f.volume = front_hypervolume(f.space, points);
  return f;
}

}  // namespace farlab
