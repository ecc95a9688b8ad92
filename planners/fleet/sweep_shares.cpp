#include "planners/fleet/sweep_shares.h"

#include <algorithm>
#include <numbers>
#include <numeric>

#include "sim/portable_math.h"

namespace farlab {

std::vector<std::vector<int>> sweep_shares(const FieldDefinition& field, int k) {
  const Cell base = field.cell(field.base_index());
  const int n = field.poi_count();
  std::vector<double> bearing(n);
  std::vector<long> distance2(n);
  for (int poi = 0; poi < n; ++poi) {
    const Cell c = field.pois()[poi].cell;
    const long dx = c.x - base.x, dy = c.y - base.y;
    bearing[poi] = portable::atan2(static_cast<double>(dy), static_cast<double>(dx));
    distance2[poi] = dx * dx + dy * dy;
  }
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::ranges::sort(order, [&](int a, int b) {
    if (bearing[a] != bearing[b]) return bearing[a] < bearing[b];
    return distance2[a] != distance2[b] ? distance2[a] < distance2[b] : a < b;
  });
  // Start after the widest gap between neighbouring bearings, the one across -pi..pi included.
  int start = 0;
  double widest = -1;
  for (int i = 0; i < n; ++i) {
    const double from = bearing[order[(i + n - 1) % n]];
    double gap = bearing[order[i]] - from;
    if (i == 0) gap += 2 * std::numbers::pi;
    if (gap > widest) {
      widest = gap;
      start = i;
    }
  }
  std::rotate(order.begin(), order.begin() + start, order.end());
  std::vector<std::vector<int>> shares(k);
  int next = 0;
  for (int s = 0; s < k; ++s) {
    const int size = n / k + (s < n % k ? 1 : 0);
    shares[s].assign(order.begin() + next, order.begin() + next + size);
    std::ranges::sort(shares[s]);
    next += size;
  }
  return shares;
}

}  // namespace farlab
