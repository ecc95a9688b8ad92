#include "planners/route_perturbation.h"

#include <algorithm>

namespace farlab {

std::vector<int> perturbed(std::vector<int> order, Rng& rng) {
  const int n = static_cast<int>(order.size());
  const int drop = 1 + static_cast<int>(rng.below(std::max(1, n / 2)));
  const int from = static_cast<int>(rng.below(n));
  for (int k = 0; k < drop && !order.empty(); ++k) order.erase(order.begin() + (from % static_cast<int>(order.size())));
  if (n >= 8 && rng.below(2) == 0) {
    const int m = static_cast<int>(order.size());
    int a = 1 + static_cast<int>(rng.below(m - 2)), b = 1 + static_cast<int>(rng.below(m - 2));
    if (a > b) std::swap(a, b);
    std::rotate(order.begin() + a, order.begin() + b, order.end());
  }
  return order;
}

}  // namespace farlab
