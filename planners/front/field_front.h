#pragma once

#include "planners/front/exact_front.h"
#include "planners/front/front_hypervolume.h"

namespace farlab {

// A field's exact front (SPEC section 12) with its objective space and the front's hypervolume:
// what every flight is placed against (place_flight).
struct FieldFront {
  ExactFront front;
  FrontSpace space;
  double volume = 0;
};

// Throws std::invalid_argument naming the reason where exact_front refuses the field.
FieldFront field_front(const Field& field);

}  // namespace farlab
