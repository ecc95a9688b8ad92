#include "planners/front/waiting_legs.h"

#include <stdexcept>

#include "sim/grid_distances.h"

namespace farlab {

namespace {

constexpr std::uint32_t kOtherPoi = std::uint32_t{1} << 31;

}  // namespace

WaitingLegs::WaitingLegs(const Field& field, std::vector<int> candidates) : field_(&field) {
  if (candidates.size() > 31) throw std::invalid_argument("WaitingLegs: more than 31 candidates");
  node_at_.assign(field.cell_count(), -1);
  for (const Poi& poi : field.pois()) node_at_[field.index(poi.cell)] = -2;
  cells_ = {field.base_index()};
  node_at_[field.base_index()] = 0;
  for (int k : candidates) {
    cells_.push_back(field.index(field.pois()[k].cell));
    node_at_[cells_.back()] = static_cast<int>(cells_.size()) - 1;
  }
  const int n = node_count();
  std::vector<std::vector<int>> grid(n);
  for (int a = 0; a < n; ++a) grid_distances(field.width(), field.height(), field.closed(), cells_[a], grid[a]);
  free_.assign(n, std::vector<int>(n));
  between_.assign(n, std::vector<std::uint32_t>(n, 0));
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b) {
      const int d = free_[a][b] = grid[a][cells_[b]];
      if (d < 0) continue;
      // A PoI q lies on some free shortest leg exactly when the steps to it from both ends add up.
      for (const Poi& poi : field.pois()) {
        const int q = field.index(poi.cell);
        if (q == cells_[a] || q == cells_[b] || grid[a][q] < 0 || grid[b][q] < 0 || grid[a][q] + grid[b][q] != d)
          continue;
        between_[a][b] |= node_at_[q] >= 1 ? std::uint32_t{1} << (node_at_[q] - 1) : kOtherPoi;
      }
    }
  distance_.resize(field.cell_count());
  queue_.resize(field.cell_count());
}

void WaitingLegs::waiting_distances(std::uint32_t visited, int start) const {
  std::fill(distance_.begin(), distance_.end(), -1);
  const std::span<const std::uint8_t> closed = field_->closed();
  std::size_t head = 0, tail = 0;
  distance_[start] = 0;
  queue_[tail++] = start;
  while (head < tail) {
    const int at = queue_[head++];
    if (at != start && waiting(visited, at)) continue;
    for (int a = 0; a < 4; ++a) {
      const int next = field_->target(at, static_cast<Action>(a));
      if (next < 0 || closed[next] || distance_[next] >= 0) continue;
      distance_[next] = distance_[at] + 1;
      queue_[tail++] = next;
    }
  }
}

void WaitingLegs::legs(std::uint32_t visited, int from, std::vector<int>& out) const {
  const int n = node_count();
  out.resize(n);
  bool searched = false;
  for (int to = 0; to < n; ++to) {
    // Where no waiting PoI lies on any free shortest leg, one of those is the leg.
    if ((between_[from][to] & ~visited) == 0 || free_[from][to] < 0) {
      out[to] = free_[from][to];
      continue;
    }
    if (!searched) waiting_distances(visited, cells_[from]);
    searched = true;
    out[to] = distance_[cells_[to]];
  }
}

void WaitingLegs::fly_leg(std::uint32_t visited, int from, int to, std::vector<Action>& actions) const {
  const int target = cells_[to];
  waiting_distances(visited, target);
  for (int at = cells_[from]; at != target;) {
    int next = -1;
    for (int a = 0; a < 4 && next < 0; ++a) {
      const int cell = field_->target(at, static_cast<Action>(a));
      if (cell >= 0 && distance_[cell] >= 0 && distance_[cell] == distance_[at] - 1 &&
          (cell == target || !waiting(visited, cell))) {
        next = cell;
        actions.push_back(static_cast<Action>(a));
      }
    }
    at = next;
  }
}

}  // namespace farlab
