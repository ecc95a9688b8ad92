#pragma once

#include "sim/params.h"

namespace farlab {

// The most moves (L not counted) a flight that visits `visits` PoIs can take and still land
// (route_lands), or -1 if none can: a bound to compare step counts against.
int most_moves(const Params& params, int visits);

}  // namespace farlab
