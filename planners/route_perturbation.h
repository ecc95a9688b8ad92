#pragma once

#include <vector>

#include "sim/random.h"

namespace farlab {

// An iterated local search's kick: drops a random stretch of a non-empty PoI order and, on
// orders of 8 or more, reconnects three pieces of the rest in another order (double bridge).
std::vector<int> perturbed(std::vector<int> order, Rng& rng);

}  // namespace farlab
