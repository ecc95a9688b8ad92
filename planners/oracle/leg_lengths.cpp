#include "planners/oracle/leg_lengths.h"

#include "sim/grid_distances.h"

namespace farlab {

namespace {

// The most PoIs within one leg's detour whose combinations are searched (2^k searches).
constexpr int kMostDetourPois = 12;

}  // namespace

LegLengths::LegLengths(const RouteProblem& problem) : problem_(problem), nodes_(problem.node_count()) {
  const Field& f = *problem.field;
  const auto& d = problem.distance;
  std::vector<int> cells = {f.base_index()};
  for (int k : problem.candidates) cells.push_back(f.index(f.pois()[k].cell));
  // Every PoI of the field closed but the leg's ends and those of `open` (bit k: node k + 1).
  const std::span<const std::uint8_t> base = f.closed();
  std::vector<std::uint8_t> closed;
  std::vector<int> from;
  const auto leg = [&](int a, int b, const std::vector<int>& open) {
    closed.assign(base.begin(), base.end());
    for (const Poi& poi : f.pois()) closed[f.index(poi.cell)] = 1;
    closed[cells[a]] = closed[cells[b]] = 0;
    for (int bit : open) closed[cells[bit + 1]] = 0;
    grid_distances(f.width(), f.height(), closed, cells[a], from);
    return from[cells[b]];
  };

  detour_.assign(static_cast<std::size_t>(nodes_) * nodes_, -1);
  for (int a = 0; a < nodes_; ++a)
    for (int b = 0; b < nodes_; ++b) {
      if (a == b || d[a][b] < 0) continue;
      const int avoiding = leg(a, b, {});
      if (avoiding == d[a][b]) continue;
      Detour detour;
      for (int c = 1; c < nodes_; ++c)
        if (c != a && c != b && d[a][c] >= 0 && d[c][b] >= 0 &&
            (avoiding < 0 || d[a][c] + d[c][b] < avoiding))
          detour.bits.push_back(c - 1);
      if (static_cast<int>(detour.bits.size()) > kMostDetourPois) {
        // Too many to search: the way that crosses none of them, whatever is visited.
        approximate_ = true;
        detour.bits.clear();
      }
      const std::uint32_t keys = std::uint32_t{1} << detour.bits.size();
      std::vector<int> open;
      for (std::uint32_t key = 0; key < keys; ++key) {
        open.clear();
        for (std::size_t i = 0; i < detour.bits.size(); ++i)
          if (key >> i & 1) open.push_back(detour.bits[i]);
        detour.steps.push_back(key == 0 ? avoiding : leg(a, b, open));
      }
      detour_[static_cast<std::size_t>(a) * nodes_ + b] = static_cast<int>(detours_.size());
      detours_.push_back(std::move(detour));
    }
}

}  // namespace farlab
