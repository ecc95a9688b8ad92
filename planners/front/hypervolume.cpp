#include "planners/front/hypervolume.h"

#include <algorithm>
#include <vector>

namespace farlab {

double hypervolume(std::span<const std::array<double, 2>> points, const std::array<double, 2>& reference) {
  std::vector<std::array<double, 2>> inside;
  for (const auto& p : points)
    if (p[0] > reference[0] && p[1] > reference[1]) inside.push_back(p);
  // By the first objective descending: each point that reaches higher on the second than all
  // before it adds the strip between, as wide as it reaches on the first.
  std::sort(inside.begin(), inside.end(),
            [](const auto& a, const auto& b) { return a[0] > b[0] || (a[0] == b[0] && a[1] > b[1]); });
  double volume = 0, top = reference[1];
  for (const auto& p : inside)
    if (p[1] > top) {
      volume += (p[0] - reference[0]) * (p[1] - top);
      top = p[1];
    }
  return volume;
}

double hypervolume(std::span<const std::array<double, 3>> points, const std::array<double, 3>& reference) {
  std::vector<std::array<double, 3>> inside;
  for (const auto& p : points)
    if (p[0] > reference[0] && p[1] > reference[1] && p[2] > reference[2]) inside.push_back(p);
  std::sort(inside.begin(), inside.end(), [](const auto& a, const auto& b) { return a[2] > b[2]; });
  // Between two successive values of the third objective, the region is a prism over the 2-D
  // region of the points that reach at least the upper one.
  double volume = 0;
  std::vector<std::array<double, 2>> slice;
  for (std::size_t i = 0; i < inside.size();) {
    const double z = inside[i][2];
    for (; i < inside.size() && inside[i][2] == z; ++i) slice.push_back({inside[i][0], inside[i][1]});
    const double below = i < inside.size() ? inside[i][2] : reference[2];
    volume += hypervolume(slice, {reference[0], reference[1]}) * (z - below);
  }
  return volume;
}

}  // namespace farlab
