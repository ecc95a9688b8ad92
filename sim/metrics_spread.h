#pragma once

#include <span>

#include "sim/mean_std.h"
#include "sim/metrics.h"

namespace farlab {

// Flights of one plan or policy on several realisations of the fire: the mean and std of their
// metrics, and how many landed (evaluate --realisations, the experiment's unseen flights).
struct MetricsSpread {
  int count = 0;
  MeanStd coverage, lost, safety, energy;
  int returned = 0;
};

// Precondition: `flights` is not empty.
MetricsSpread spread_of(std::span<const Metrics> flights);

}  // namespace farlab
