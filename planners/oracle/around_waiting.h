#pragma once

#include <vector>

#include "sim/episode.h"

namespace farlab {

// The flight through PoIs (by index) in order from the base, each leg a shortest path that
// crosses no PoI still waiting but the leg's end (LegLengths' legs), where there is one, else a
// shortest path; then L on the base. Unlike route_actions, which prefers such moves step by
// step, it never crosses a waiting PoI where a longer way round exists: the best return must visit
// in its own order, which Eq. 13 pays by.
std::vector<Action> route_actions_around_waiting(const Field& field, const std::vector<int>& poi_order);

}  // namespace farlab
