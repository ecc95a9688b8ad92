#include "sim/metrics_spread.h"

#include <vector>

namespace farlab {

MetricsSpread spread_of(std::span<const Metrics> flights) {
  std::vector<double> coverage, lost, safety, energy;
  MetricsSpread s;
  s.count = static_cast<int>(flights.size());
  for (const Metrics& m : flights) {
    coverage.push_back(m.coverage);
    lost.push_back(m.lost);
    safety.push_back(m.safety);
    energy.push_back(m.energy);
    s.returned += m.returned ? 1 : 0;
  }
  s.coverage = mean_std(coverage);
  s.lost = mean_std(lost);
  s.safety = mean_std(safety);
  s.energy = mean_std(energy);
  return s;
}

}  // namespace farlab
