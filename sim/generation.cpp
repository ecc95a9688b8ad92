#include "sim/generation.h"

#include <fmt/format.h>

#include <stdexcept>

#include "sim/grid_distances.h"
#include "sim/random.h"

namespace farlab {

namespace {

// Far beyond what any satisfiable request needs (forest12's hardest row takes a few
// hundred), small enough that an impossible request fails in well under a second.
constexpr int kMaxDraws = 100000;

void check_request(const GenerationRequest& r) {
  Scenario probe;
  probe.width = r.width;
  probe.height = r.height;
  probe.base = r.base;
  probe.no_fly = r.no_fly;
  probe.params = r.params;
  if (auto problem = find_scenario_problem(probe))
    throw std::invalid_argument(problem->field + ": " + problem->message);
  const Configuration& c = r.counts;
  if (c.pois < 0 || c.fires < 0 || c.obstacles < 0)
    throw std::invalid_argument("counts of PoIs, fires and obstacles must not be negative");
  if (c.pois > kMaxPois) throw std::invalid_argument(fmt::format("at most {} PoIs are supported", kMaxPois));
  const long room = static_cast<long>(r.width) * r.height - 1 - static_cast<long>(r.no_fly.size());
  if (static_cast<long>(c.pois) + c.fires + c.obstacles > room)
    throw std::invalid_argument(fmt::format(
        "{} fires + {} obstacles + {} PoIs do not fit in the {} cells of a {}x{} "
        "field besides the base{}",
        c.fires, c.obstacles, c.pois, room, r.width, r.height, r.no_fly.empty() ? "" : " and no-fly cells"));
}

}  // namespace

Scenario generate_scenario(const GenerationRequest& r) {
  check_request(r);
  const int n = r.width * r.height;
  const int base = r.base.y * r.width + r.base.x;
  Rng rng(r.seed);
  std::vector<int> pool;
  std::vector<std::uint8_t> outside(n, 0);  // the base and the no-fly cells: never drawn on
  outside[base] = 1;
  for (Cell c : r.no_fly) outside[c.y * r.width + c.x] = 1;
  std::vector<std::uint8_t> blocked(n);
  std::vector<int> distance;
  std::vector<int> drawn;
  for (int attempt = 0; attempt < kMaxDraws; ++attempt) {
    pool.clear();
    for (int i = 0; i < n; ++i)
      if (!outside[i]) pool.push_back(i);
    drawn.clear();
    // Swap-remove keeps each draw uniform over the cells still free.
    for (int k = 0; k < r.counts.fires + r.counts.obstacles + r.counts.pois; ++k) {
      const auto at = static_cast<std::size_t>(rng.below(pool.size()));
      drawn.push_back(pool[at]);
      pool[at] = pool.back();
      pool.pop_back();
    }
    const int blockers = r.counts.fires + r.counts.obstacles;
    blocked = outside;
    blocked[base] = 0;
    for (int k = 0; k < blockers; ++k) blocked[drawn[k]] = 1;
    grid_distances(r.width, r.height, blocked, base, distance);
    bool reachable = true;
    for (std::size_t k = blockers; k < drawn.size() && reachable; ++k) reachable = distance[drawn[k]] >= 0;
    if (!reachable) continue;

    Scenario s;
    s.name = r.name.empty() ? fmt::format("random-{}x{}-{}-{}-{}-s{}", r.width, r.height, r.counts.pois, r.counts.fires,
                                          r.counts.obstacles, r.seed)
                            : r.name;
    s.width = r.width;
    s.height = r.height;
    s.base = r.base;
    s.no_fly = r.no_fly;
    s.params = r.params;
    const auto cell = [&](int i) { return Cell{i % r.width, i / r.width}; };
    for (int k = 0; k < static_cast<int>(drawn.size()); ++k) {
      auto& list = k < r.counts.fires ? s.fires : k < blockers ? s.obstacles : s.pois;
      list.push_back(cell(drawn[k]));
    }
    return s;
  }
  throw std::invalid_argument(
      fmt::format("no draw with every PoI reachable from the base in {} attempts; "
                  "use fewer fires or obstacles",
                  kMaxDraws));
}

Scenario generate_preset_scenario(const Preset& preset, const Configuration& c, std::uint64_t seed) {
  GenerationRequest r;
  r.width = r.height = preset.side;
  r.counts = c;
  r.seed = seed;
  r.name = fmt::format("{}-{}-{}-{}-s{}", preset.name, c.pois, c.fires, c.obstacles, seed);
  return generate_scenario(r);
}

}  // namespace farlab
