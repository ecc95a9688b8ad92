#include "planners/mpc/chance_constrained_fire.h"

#include <algorithm>
#include <cmath>

namespace farlab {

std::vector<int> chance_constrained_fire(const Forecast& forecast, double risk) {
  const int members = forecast.members();
  // The k-th earliest ignition, k the fewest members that make a share of at least `risk`.
  const int k = std::clamp(static_cast<int>(std::ceil(risk * members)), 1, members);
  std::vector<int> fire(static_cast<std::size_t>(forecast.cell_count()));
  std::vector<int> ticks(static_cast<std::size_t>(members));
  for (int cell = 0; cell < forecast.cell_count(); ++cell) {
    for (int m = 0; m < members; ++m) ticks[m] = forecast.ignition_ticks(m)[cell];
    std::nth_element(ticks.begin(), ticks.begin() + (k - 1), ticks.end());
    fire[cell] = ticks[k - 1];
  }
  return fire;
}

}  // namespace farlab
