// Random flights on random dynamic fields, replayed by sim and by the independent reading of
// SPEC in dynamics_reference.h: the cells, the fire, the PoIs and the metrics agree exactly, and
// the trajectory the reference writes checks out against sim's replay.
#include <gtest/gtest.h>

#include "sim/episode_record.h"
#include "sim/generation.h"
#include "sim/random.h"
#include "sim/trajectory.h"
#include "sim/world.h"
#include "tests/sim/dynamics_reference.h"

namespace farlab {
namespace {

Scenario random_dynamic_scenario(Rng& rng, int index) {
  GenerationRequest request;
  request.width = 4 + static_cast<int>(rng.below(9));
  request.height = 4 + static_cast<int>(rng.below(9));
  const int cells = request.width * request.height;
  request.counts = {1 + static_cast<int>(rng.below(cells / 6)), 1 + static_cast<int>(rng.below(cells / 10)),
                    static_cast<int>(rng.below(cells / 12))};
  request.seed = rng.next();
  request.name = "random-" + std::to_string(index);
  Scenario s = generate_scenario(request);
  Dynamics d;
  d.every = 1 + static_cast<int>(rng.below(4));
  d.p_burn = rng.below(5) == 0 ? static_cast<double>(rng.below(2)) : rng.uniform();
  d.wind_to = static_cast<Wind>(rng.below(kWindCount));
  d.wind_speed = rng.below(3) == 0 ? 0.0 : 10 * rng.uniform();
  d.seed = rng.next();
  d.flee = rng.below(2) == 0;
  s.dynamics = d;
  if (rng.below(4) == 0) s.params.max_steps = 1 + static_cast<int>(rng.below(60));
  return s;
}

TEST(DynamicsReference, RandomFlightsAgreeWithAnIndependentReplay) {
  Rng rng(2026);
  constexpr int kFields = 300;
  for (int n = 0; n < kFields; ++n) {
    const Scenario s = random_dynamic_scenario(rng, n);
    SCOPED_TRACE(s.name);
    const Field field(s);
    testing::ReferenceEpisode reference(s);
    std::vector<Action> actions;
    std::vector<Cell> cells{reference.uav()};
    // Mostly moves, now and then a landing or a hover; the battery ends every flight.
    while (!reference.ended()) {
      const auto a = static_cast<Action>(rng.below(12) == 0 ? 4 : rng.below(4));
      actions.push_back(a);
      reference.step(action_letter(a));
      cells.push_back(reference.uav());
    }
    const EpisodeRecord r = replay(field, actions);
    ASSERT_EQ(r.steps(), static_cast<int>(actions.size()));
    EXPECT_EQ(r.cells, cells);
    const EpisodeState& end = r.final_state;
    for (int c = 0; c < field.cell_count(); ++c)
      ASSERT_EQ(burning(field, end, c), reference.burning(field.cell(c))) << to_string(field.cell(c));
    for (int p = 0; p < field.poi_count(); ++p) {
      EXPECT_EQ(field.cell(poi_cell(field, end, p)), reference.poi(p)) << "PoI " << p;
      EXPECT_EQ(end.lost.contains(p), reference.lost(p)) << "PoI " << p;
    }
    const auto& t = reference.totals();
    const Metrics& m = r.metrics;
    EXPECT_EQ(m.steps, t.steps);
    EXPECT_EQ(m.collisions, t.collisions);
    EXPECT_EQ(m.lost, t.lost);
    EXPECT_EQ(m.returned, t.returned);
    EXPECT_EQ(m.reward, t.reward);
    EXPECT_EQ(m.coverage, field.poi_count() == 0 ? 1.0 : static_cast<double>(t.visited) / field.poi_count());
    EXPECT_EQ(m.energy, std::max(0.0, t.battery) / s.params.CE);
    EXPECT_EQ(m.safety, static_cast<double>(t.steps - t.collisions) / t.steps);

    // The trajectory file the reference would write (core metrics only) checks out.
    Trajectory written{s, "random", actions, cells, {}, false};
    written.metrics.coverage = m.coverage;
    written.metrics.safety = static_cast<double>(t.steps - t.collisions) / t.steps;
    written.metrics.energy = std::max(0.0, t.battery) / s.params.CE;
    written.metrics.steps = t.steps;
    written.metrics.collisions = t.collisions;
    written.metrics.returned = t.returned;
    written.metrics.reward = t.reward;
    written.metrics.lost = t.lost;
    EXPECT_EQ(trajectory_disagreements(written, r), std::vector<std::string>{});
  }
}

}  // namespace
}  // namespace farlab
