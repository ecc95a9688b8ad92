#include "planners/ga/ga_planner.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>

#include "planners/ga/parallel_for.h"
#include "tests/planners/builtin_values.h"
#include "tests/planners/planner_checks.h"
#include "tests/planners/small_field.h"
#include "tests/sim/ascii_field.h"

namespace farlab {
namespace {

testing::MakePlanner make_ga() {
  return [](std::uint64_t seed) {
    return std::make_unique<GaPlanner>(testing::small_learning_field(), testing::values_of("ga", "tuned"), seed);
  };
}

TEST(Ga, LearnsTheSmallFieldToFullCoverageAndReturns) {
  GaPlanner p(testing::small_learning_field(), testing::values_of("ga", "tuned"), 1);
  p.train({}, {}, {});
  EXPECT_TRUE(p.converged());  // stopped by the patience rule, not the generation cap
  const Metrics m = testing::greedy_metrics(p);
  EXPECT_EQ(m.coverage, 1.0);
  EXPECT_EQ(m.safety, 1.0);
  EXPECT_TRUE(m.returned);
  // One record per generation, the fittest genome's episode: its reward is the best fitness.
  ASSERT_FALSE(p.records().empty());
  EXPECT_EQ(p.records().back().reward, p.records().back().extra[0]);
  EXPECT_EQ(p.records().back().reward, m.reward);
}

TEST(Ga, ResultsDoNotDependOnTheThreadCount) {
  PlannerValues one_thread = testing::values_of("ga", "tuned"), three_threads = one_thread;
  one_thread.set("threads", "1");
  three_threads.set("threads", "3");
  GaPlanner one(testing::small_learning_field(), one_thread, 4),
      many(testing::small_learning_field(), three_threads, 4);
  one.train({60, 0}, {}, {});
  many.train({60, 0}, {}, {});
  nlohmann::json a = one.save(), b = many.save();
  a["parameters"].erase("threads");
  b["parameters"].erase("threads");
  EXPECT_EQ(a, b);
}

TEST(Ga, DeterministicForASeedAndRoundTripsThroughJson) { testing::expect_deterministic_and_round_trip(make_ga(), 30); }

// Carried over to an edited field (the window's keep-training), the best genome is measured on
// that field: a wall across its flight makes it worse there, and training goes on from there.
TEST(Ga, LoadedOnAnEditedFieldMeasuresItsBestThere) {
  GaPlanner trained(testing::small_learning_field(), testing::values_of("ga", "tuned"), 2);
  trained.train({40, 0}, {}, {});
  const nlohmann::json saved = trained.save();
  Scenario edited = testing::small_learning_field()->scenario();
  const EpisodeRecord flight = greedy_episode(trained);
  const auto free = [&](Cell c) {
    return c != edited.base && std::ranges::find(edited.pois, c) == edited.pois.end() &&
           std::ranges::find(edited.obstacles, c) == edited.obstacles.end();
  };
  for (std::size_t k = 2; k + 2 < flight.cells.size() && edited.obstacles.size() < 2; ++k)
    if (free(flight.cells[k])) edited.obstacles.push_back(flight.cells[k]);
  ASSERT_EQ(edited.obstacles.size(), 2u);
  GaPlanner carried(std::make_shared<const Field>(edited), testing::values_of("ga", "tuned"), 2);
  carried.load(saved);
  const double there = carried.save().at("best_fitness").get<double>();
  EXPECT_LT(there, saved.at("best_fitness").get<double>());
  EXPECT_EQ(there, greedy_episode(carried).metrics.reward);
  GaPlanner same(testing::small_learning_field(), testing::values_of("ga", "tuned"), 2);
  same.load(saved);
  EXPECT_EQ(same.save(), saved);
}

TEST(Ga, HonoursBudgetsProgressAndStop) {
  testing::expect_budget_progress_and_stop([](std::uint64_t seed) {
    PlannerValues values = testing::values_of("ga", "tuned");
    values.set("patience", "100000000");  // so that only the budgets end training
    return std::make_unique<GaPlanner>(testing::small_learning_field(), values, seed);
  });
}

TEST(Ga, MaskedDecodingSkipsUselessGenesAndRawDecodingFliesThem) {
  // B P F over a free row: east visits the PoI, east again hits the fire; L off the base hovers.
  const Field f(testing::ascii_field({"BPF", "..."}));
  const HomePolicy home(f);
  const ActionMask masked(f, true), raw(f, false);
  const RewardWeights paper;
  const std::vector<Gene> genes = {1, 1, 4, 3, 4};  // E E L W L
  const GenomeFlight skip = genome_flight({&f, &masked, &home, &paper}, genes);
  EXPECT_EQ(skip.actions, (std::vector<Action>{Action::East, Action::West, Action::Land}));
  const GenomeFlight all = genome_flight({&f, &raw, &home, &paper}, genes);
  EXPECT_EQ(all.actions, (std::vector<Action>{Action::East, Action::East, Action::Land, Action::West, Action::Land}));
  EXPECT_DOUBLE_EQ(genome_fitness({&f, &masked, &home, &paper}, genes), skip.reward);
  // Out of genes in the air: the home policy lands it.
  const GenomeFlight cut = genome_flight({&f, &masked, &home, &paper}, std::vector<Gene>{1});
  EXPECT_EQ(cut.actions, (std::vector<Action>{Action::East, Action::West, Action::Land}));
}

TEST(Ga, OffTheEvolvedFlightItGoesHomeAndLands) {
  GaPlanner p(testing::small_learning_field(), testing::values_of("ga", "tuned"), 1);
  p.train({5, 0}, {}, {});
  EpisodeState s = start_episode(p.field());
  s.steps = 3;  // a state the best flight never had
  s.cell = p.field().index({4, 0});
  for (int k = 0; k < 30 && !s.done(); ++k) step(p.field(), s, p.act(Present(p.field(), s)));
  EXPECT_TRUE(s.done());
  EXPECT_EQ(s.end, EpisodeEnd::Landed);
  EXPECT_EQ(s.collisions, 0);
}

TEST(ActionMask, AllowsOnlyHelpfulActionsAndNeverNone) {
  // (0,2) is walled in by the obstacle above, the fire beside it and the edges.
  const Field f(testing::ascii_field({"B.F", "O..", ".F."}));
  const ActionMask mask(f, true), all(f, false);
  EXPECT_EQ(mask.bits(f.index({0, 0})), 0b10010);  // E and L on the base
  EXPECT_EQ(mask.bits(f.index({1, 0})), 0b01100);  // S, W: not into the fire, not off the field, no L
  EXPECT_EQ(mask.bits(f.index({0, 2})), 0b10000);  // unreachable: L only
  for (int cell = 0; cell < f.cell_count(); ++cell) {
    EXPECT_GE(mask.count(cell), 1);
    EXPECT_EQ(all.count(cell), kActionCount);
  }
  Rng rng(1);
  for (int k = 0; k < 100; ++k) EXPECT_TRUE(mask.allows(1, random_allowed_action(mask, 1, rng)));
}

// With home_when_done, once every PoI is visited only the moves a step closer to the base (round
// the obstacle) and L on it are left; while one waits, the usual mask.
TEST(ActionMask, WhenNoPoiIsWaitingOnlyTheWayHomeIsLeft) {
  const Field f(testing::ascii_field({"B.O.", "..OP", "...."}));
  const ActionMask home(f, true, true), usual(f, true);
  EpisodeState s = start_episode(f);
  s.cell = f.index({3, 1});
  EXPECT_EQ(home.bits(Present(f, s)),
            usual.bits(Present(f, s)));  // the PoI waits (it is under the UAV, not yet visited)
  s.visited.insert(0);
  s.visited_count = 1;
  EXPECT_EQ(home.bits(Present(f, s)), 0b00100);  // S: the way round the obstacle (N leads to a dead end)
  s.cell = f.index({1, 1});
  EXPECT_EQ(home.bits(Present(f, s)), 0b01001);  // N or W, both one step closer
  s.cell = f.index({0, 0});
  EXPECT_EQ(home.bits(Present(f, s)), 0b10000);  // on the base: L
  EXPECT_EQ(usual.bits(Present(f, s)), 0b10110);
  const ActionMask unmasked(f, false, true);
  EXPECT_EQ(unmasked.bits(Present(f, s)), 0b11111);  // the rule is part of the mask
}

TEST(ParallelFor, RunsEveryIndexOnceOverManyRounds) {
  ParallelFor pool(3);
  EXPECT_EQ(pool.threads(), 3);
  std::vector<int> hits(1000);
  for (int round = 0; round < 50; ++round) {
    std::vector<std::atomic<int>> count(1000);
    pool.run(1000, [&](int i) { count[i].fetch_add(1); });
    for (int i = 0; i < 1000; ++i) hits[i] += count[i].load();
  }
  for (int h : hits) EXPECT_EQ(h, 50);
  pool.run(0, [](int) { FAIL(); });
}

}  // namespace
}  // namespace farlab
