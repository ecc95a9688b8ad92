#include "sim/field_check.h"

#include <fmt/format.h>

#include "sim/episode.h"
#include "sim/grid_distances.h"

namespace farlab {

namespace {

std::string cell_list(const std::vector<Cell>& cells) {
  std::string out;
  for (Cell c : cells) out += (out.empty() ? "" : ", ") + to_string(c);
  return out;
}

const char* plural(std::size_t n, const char* one, const char* many) { return n == 1 ? one : many; }

}  // namespace

std::vector<FieldIssue> check_field(const Scenario& s) {
  const int n = s.width * s.height;
  const auto index = [&](Cell c) { return c.y * s.width + c.x; };
  std::vector<std::uint8_t> blocked(n, 0);
  for (Cell c : s.fires) blocked[index(c)] = 1;
  for (Cell c : s.obstacles) blocked[index(c)] = 1;
  for (Cell c : s.no_fly) blocked[index(c)] = 1;
  const char* wall_kinds = s.no_fly.empty() ? "fire or obstacles" : "fire, obstacles or no-fly cells";
  const char* free_path = s.no_fly.empty() ? "fire- and obstacle-free" : "fire-, obstacle- and no-fly-free";
  const int base = index(s.base);
  std::vector<FieldIssue> issues;

  std::vector<Cell> on_blocked;
  std::vector<Cell> flyable;
  for (Cell c : s.pois) (blocked[index(c)] || index(c) == base ? on_blocked : flyable).push_back(c);
  if (!on_blocked.empty())
    issues.push_back({FieldIssueKind::PoiOnBlockedCell, on_blocked,
                      fmt::format("{} on a fire, an obstacle or the base: {}",
                                  plural(on_blocked.size(), "PoI stands", "PoIs stand"), cell_list(on_blocked))});

  std::vector<Cell> walls;
  int open_neighbours = 0;
  for (int a = 0; a < 4; ++a) {
    const Cell to{s.base.x + kActionDx[a], s.base.y + kActionDy[a]};
    if (to.x < 0 || to.y < 0 || to.x >= s.width || to.y >= s.height) continue;
    (blocked[index(to)] ? walls.push_back(to) : void(++open_neighbours));
  }
  if (open_neighbours == 0) {
    walls.insert(walls.begin(), s.base);
    issues.push_back({FieldIssueKind::BaseWalledIn, walls,
                      fmt::format("the base at {} is walled in by {} on every side", to_string(s.base), wall_kinds)});
  }

  std::vector<int> distance;
  grid_distances(s.width, s.height, blocked, base, distance);
  std::vector<Cell> unreachable;
  std::vector<Cell> too_far;
  double worst_energy = 0;
  const Params& p = s.params;
  for (Cell c : flyable) {
    const int d = distance[index(c)];
    if (d < 0) {
      unreachable.push_back(c);
      continue;
    }
    // Out and back on the shortest path with one visit; the landing step may use the
    // last of the battery, so only the flight before it must leave some charge.
    const double before_landing = 2.0 * d * p.E_base + p.alpha;
    const bool over_battery = p.CE - before_landing <= kEmptyBattery;
    const bool over_steps = p.max_steps && 2 * d + 1 > *p.max_steps;
    if (over_battery || over_steps) {
      too_far.push_back(c);
      worst_energy = std::max(worst_energy, before_landing + p.E_base);
    }
  }
  if (!unreachable.empty())
    issues.push_back({FieldIssueKind::UnreachablePoi, unreachable,
                      fmt::format("{} no {} path from the base: {}", plural(unreachable.size(), "PoI has", "PoIs have"),
                                  free_path, cell_list(unreachable))});
  if (!too_far.empty())
    issues.push_back(
        {FieldIssueKind::PoiBeyondBattery, too_far,
         fmt::format("{} beyond the battery even alone (up to {:.4g} energy there and back with CE {:.4g}{}): {}",
                     plural(too_far.size(), "PoI is", "PoIs are"), worst_energy, p.CE,
                     p.max_steps ? fmt::format(", or more than max_steps {}", *p.max_steps) : "", cell_list(too_far))});
  return issues;
}

}  // namespace farlab
