#include "planners/oracle/leg_lengths.h"

#include <limits>

#include "sim/grid_distances.h"

namespace farlab {

namespace {

// The most PoIs within one leg's detour whose combinations are kept (2^k entries).
constexpr int kMostKeptPois = 16;

}  // namespace

LegLengths::LegLengths(const RouteProblem& problem) : problem_(problem), nodes_(problem.node_count()) {
  const Field& f = *problem.field;
  const auto& d = problem.distance;
  std::vector<int> cells = {f.base_index()};
  for (int k : problem.candidates) cells.push_back(f.index(f.pois()[k].cell));
  std::vector<std::uint8_t> closed(f.closed().begin(), f.closed().end());
  for (const Poi& poi : f.pois()) closed[f.index(poi.cell)] = 1;
  std::vector<int> from;
  clear_.assign(nodes_, std::vector<int>(nodes_, -1));
  for (int a = 0; a < nodes_; ++a)
    for (int b = 0; b < nodes_; ++b) {
      const std::uint8_t was_a = closed[cells[a]], was_b = closed[cells[b]];
      closed[cells[a]] = closed[cells[b]] = 0;
      grid_distances(f.width(), f.height(), closed, cells[a], from);
      clear_[a][b] = from[cells[b]];
      closed[cells[a]] = was_a;
      closed[cells[b]] = was_b;
    }

  detour_.assign(static_cast<std::size_t>(nodes_) * nodes_, -1);
  for (int a = 0; a < nodes_; ++a)
    for (int b = 0; b < nodes_; ++b) {
      if (a == b || d[a][b] < 0 || clear_[a][b] == d[a][b]) continue;
      // A PoI shortens the leg only if the way through it is shorter than the clear one.
      Detour detour;
      for (int c = 1; c < nodes_; ++c)
        if (c != a && c != b && d[a][c] >= 0 && d[c][b] >= 0 && (clear_[a][b] < 0 || d[a][c] + d[c][b] < clear_[a][b]))
          detour.bits.push_back(c - 1);
      if (static_cast<int>(detour.bits.size()) <= kMostKeptPois)
        detour.steps.assign(std::size_t{1} << detour.bits.size(), kUnknown);
      detour_[static_cast<std::size_t>(a) * nodes_ + b] = static_cast<int>(detours_.size());
      detours_.push_back(std::move(detour));
    }
}

int LegLengths::length(const std::vector<int>& order) {
  std::vector<bool> visited(nodes_, false);
  const auto crossable = [&](int bit) { return static_cast<bool>(visited[bit + 1]); };
  int total = 0, at = 0;
  for (int node : order) {
    const int leg = steps(crossable, at, node);
    if (leg < 0) return -1;
    total += leg;
    visited[node] = true;
    at = node;
  }
  const int home = steps(crossable, at, 0);
  return home < 0 ? -1 : total + home;
}

int LegLengths::hops(int a, int b) {
  // A* from a over the nodes passed through and b (last), on the dense graph of clear hops, the
  // distance to b (which no way beats) its estimate: the nodes far off the way are never expanded.
  constexpr int kFar = std::numeric_limits<int>::max() / 2;
  const auto& d = problem_.distance;
  through_.push_back(b);
  const std::size_t k = through_.size();
  dist_.resize(k);
  done_.assign(k, false);
  for (std::size_t i = 0; i < k; ++i) dist_[i] = clear_[a][through_[i]] >= 0 ? clear_[a][through_[i]] : kFar;
  for (;;) {
    std::size_t next = k;
    int best = kFar;
    for (std::size_t i = 0; i < k; ++i)
      if (!done_[i] && dist_[i] < kFar && dist_[i] + d[through_[i]][b] < best) {
        best = dist_[i] + d[through_[i]][b];
        next = i;
      }
    if (next == k) return -1;
    if (next == k - 1) return dist_[next];
    done_[next] = true;
    const std::vector<int>& from = clear_[through_[next]];
    for (std::size_t i = 0; i < k; ++i)
      if (const int hop = from[through_[i]]; !done_[i] && hop >= 0 && dist_[next] + hop < dist_[i])
        dist_[i] = dist_[next] + hop;
  }
}

}  // namespace farlab
