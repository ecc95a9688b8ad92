#include "sim/risk.h"

#include <cmath>
#include <limits>

namespace farlab {

std::string_view risk_name(Risk risk) {
  constexpr std::array<std::string_view, kRiskCount> names = {"HR", "MR", "LR"};
  return names[static_cast<int>(risk)];
}

double distance_to_nearest_fire(Cell cell, std::span<const Cell> fires) {
  // Compare squared integer distances, take one square root: exact for whole distances,
  // so the class boundaries of Eq. 3 fall where a user writing d_high = 1 or 3 expects.
  long best = std::numeric_limits<long>::max();
  for (Cell f : fires) {
    const long dx = f.x - cell.x, dy = f.y - cell.y;
    best = std::min(best, dx * dx + dy * dy);
  }
  if (fires.empty()) return std::numeric_limits<double>::infinity();
  return std::sqrt(static_cast<double>(best));
}

Risk classify_risk(double d, const Params& params) {
  if (d <= params.d_high) return Risk::High;
  if (d <= params.d_mod) return Risk::Moderate;
  return Risk::Low;
}

}  // namespace farlab
