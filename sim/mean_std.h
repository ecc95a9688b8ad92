#pragma once

#include <span>

namespace farlab {

// A metric over the seeds (runs) of one configuration and planner: the mean and the sample
// standard deviation (n - 1; 0 for a single value).
struct MeanStd {
  double mean = 0;
  double std = 0;
};

// Precondition: `values` is not empty.
MeanStd mean_std(std::span<const double> values);

}  // namespace farlab
