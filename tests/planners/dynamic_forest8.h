#pragma once

// Forest8 fields on spreading fire and learners flown on them against the best flight that lands:
// shared by tests/planners/dynamic_learners_test.cpp and the measurements of docs/planners.md
// (tests/planners/dynamic_learners_measure.cpp).
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <initializer_list>
#include <memory>
#include <utility>

#include "planners/planner.h"
#include "sim/generation.h"
#include "sim/trajectory.h"
#include "tests/planners/timed_brute_force.h"

namespace farlab::testing {

// A Forest8 row with the fire of docs/dynamics.md: a tick every 5 steps, p_burn 0.3, wind to SE at 5 m/s.
inline std::shared_ptr<const Field> forest8_fire(int pois, std::uint64_t seed) {
  const Preset& preset = *find_preset("forest8");
  Configuration row = preset.configurations.front();
  for (const Configuration& c : preset.configurations)
    if (c.pois == pois) row = c;
  Scenario s = generate_preset_scenario(preset, row, seed);
  s.dynamics = Dynamics{5, 0.3, Wind::SE, 5.0, seed + 6, false};
  return std::make_shared<const Field>(std::move(s));
}

// PoIs visited by the planner's greedy flight (coverage, SPEC section 3: landed or not).
inline int visited(const Field& field, const Planner& planner) {
  return static_cast<int>(std::lround(replay(field, greedy_actions(planner)).metrics.coverage * field.poi_count()));
}

inline PlannerValues with(PlannerValues values, std::initializer_list<std::pair<const char*, const char*>> set) {
  for (auto [name, value] : set) values.set(name, value);
  return values;
}

// A planner's PoIs visited against the best flight that lands, by brute force (exact on these
// fields), summed over Forest8 fields with 16 PoIs and seeds `first`..`last`: visited on any
// flight (the paper's reward pays visits whether or not the UAV comes back), visited on the
// flights that land, the best, and the fields whose flight lands; one line per field.
struct AgainstBest {
  int visited = 0, landed = 0, best = 0, fields_landed = 0;
};

template <class MakePlanner>
AgainstBest against_best(std::uint64_t first, std::uint64_t last, const MakePlanner& make) {
  AgainstBest sum;
  for (std::uint64_t seed = first; seed <= last; ++seed) {
    const auto field = forest8_fire(16, seed);
    const std::unique_ptr<Planner> planner = make(field, seed);
    planner->train({}, {}, {});
    const Metrics m = replay(*field, greedy_actions(*planner)).metrics;
    const BruteForceBest b = timed_brute_force_best(*field);
    const int v = visited(*field, *planner);
    std::printf("field %llu: %d visited (steps %d, lost %d, SR %.3f, returned %d), best %d (steps %d)\n",
                static_cast<unsigned long long>(seed), v, m.steps, m.lost, m.safety, m.returned, b.visited, b.steps);
    std::fflush(stdout);  // a line per field as it is done, through a pipe too
    sum.visited += v;
    sum.landed += m.returned ? v : 0;
    sum.best += b.visited;
    sum.fields_landed += m.returned;
  }
  std::printf("total: visited %d, on flights that land %d, best %d\n", sum.visited, sum.landed, sum.best);
  return sum;
}

}  // namespace farlab::testing
