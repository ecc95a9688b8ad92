#pragma once

#include "sim/present.h"

namespace farlab {

// Potential-based reward shaping (Ng, Harada and Russell 1999): a learner adds
// F = gamma * Phi(s') - Phi(s) to each reward it learns from, which leaves the optimal policy
// of the environment's reward unchanged. Phi(s) = weight * (P_v - d / M^2): the PoIs visited,
// less the flight distance d (around the fire and obstacles of the moment) to the nearest
// waiting PoI, or home when none is reachable, over the cell count. Phi = 0 once the episode
// has ended, so the shaping of a whole episode sums to -Phi(start) (gamma 1). It pays a visit
// when it happens, which Eq. 13 does not where no LR PoI waits (N_LR = 0), and takes it back
// at the end, where r_end pays it.
double shaping_potential(const Present& now, double weight);

}  // namespace farlab
