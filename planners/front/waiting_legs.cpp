#include "planners/front/waiting_legs.h"

#include <bit>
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
  std::vector<std::vector<int>>& grid = grid_;
  grid.resize(n);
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
  clear_.resize(static_cast<std::size_t>(n) * n);
  distance_.resize(field.cell_count());
  queue_.resize(field.cell_count());
  reached_.resize(field.cell_count());
  frontier_.resize(field.cell_count());
}

bool WaitingLegs::free_leg_clear(int from, int to, std::uint32_t waiting) const {
  // The waiting candidates as an index over the leg's own `between` bits (the PoIs that are no
  // candidates always wait).
  const std::uint32_t between = between_[from][to] & ~kOtherPoi;
  if (std::popcount(between) > 16) return search_free_leg(from, to, waiting);
  std::uint32_t index = 0;
  int bit = 0;
  for (std::uint32_t m = between; m; m &= m - 1, ++bit)
    if (waiting & m & (~m + 1)) index |= std::uint32_t{1} << bit;
  std::vector<std::int8_t>& known = clear_[static_cast<std::size_t>(from) * node_count() + to];
  if (known.empty()) known.assign(std::size_t{1} << std::popcount(between), -1);
  if (known[index] < 0) known[index] = search_free_leg(from, to, waiting);
  return known[index] != 0;
}

bool WaitingLegs::search_free_leg(int from, int to, std::uint32_t waiting) const {
  const std::vector<int>& ahead = grid_[from];
  const std::vector<int>& behind = grid_[to];
  const int length = free_[from][to], target = cells_[to];
  const auto crosses = [&](int cell) {
    const int node = node_at_[cell];
    return node == -2 || (node >= 1 && (waiting >> (node - 1) & 1));
  };
  // A cell is on a free shortest leg when its steps from both ends add up to the leg's.
  std::fill(reached_.begin(), reached_.end(), 0);
  std::size_t head = 0, tail = 0;
  frontier_[tail++] = cells_[from];
  reached_[cells_[from]] = 1;
  while (head < tail) {
    const int at = frontier_[head++];
    if (at == target) return true;
    for (int a = 0; a < 4; ++a) {
      const int next = field_->target(at, static_cast<Action>(a));
      if (next < 0 || reached_[next] || ahead[next] != ahead[at] + 1 || ahead[next] + behind[next] != length) continue;
      if (next != target && crosses(next)) continue;
      reached_[next] = 1;
      frontier_[tail++] = next;
    }
  }
  return false;
}

void WaitingLegs::waiting_distances(std::uint32_t visited, int start, std::uint64_t wanted) const {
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
      // Breadth first, a node's steps are final when it is reached.
      if (const int node = node_at_[next]; wanted && node >= 0 && (wanted &= ~(std::uint64_t{1} << node)) == 0) return;
    }
  }
}

void WaitingLegs::legs(std::uint32_t visited, int from, std::vector<int>& out) const {
  const int n = node_count();
  out.assign(n, -1);
  std::uint64_t wanted = 0;  // the nodes whose free shortest legs all cross a waiting PoI
  for (int to = 0; to < n; ++to) {
    if (to > 0 && (visited >> (to - 1) & 1)) continue;
    // Where a free shortest leg crosses no waiting PoI, it is the leg.
    const std::uint32_t waiting = between_[from][to] & ~visited;
    if (waiting == 0 || free_[from][to] < 0 || free_leg_clear(from, to, waiting & ~kOtherPoi))
      out[to] = free_[from][to];
    else
      wanted |= std::uint64_t{1} << to;
  }
  if (wanted == 0) return;
  waiting_distances(visited, cells_[from], wanted);
  for (int to = 0; to < n; ++to)
    if (wanted >> to & 1) out[to] = distance_[cells_[to]];
}

void WaitingLegs::fly_leg(std::uint32_t visited, int from, int to, std::vector<Action>& actions) const {
  const int target = cells_[to];
  waiting_distances(visited, target, 0);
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
