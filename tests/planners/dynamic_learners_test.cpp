// Q-learning and the GA on spreading fire (SPEC section 7): the fire tick in the state, training
// on fresh fires, and the flights against the best any flight can do.
#include <gtest/gtest.h>

#include <string_view>

#include "planners/ga/ga_planner.h"
#include "planners/qlearning/qlearning_planner.h"
#include "sim/fire_realisation.h"
#include "sim/generation.h"
#include "sim/trajectory.h"
#include "tests/planners/builtin_values.h"
#include "tests/planners/dynamic_forest8.h"
#include "tests/planners/planner_checks.h"
#include "tests/planners/timed_brute_force.h"

namespace farlab {
namespace {

using testing::against_best;
using testing::AgainstBest;
using testing::forest8_fire;
using testing::visited;
using testing::with;

// The tuned values trained on the field's own fire, as these tests compare against it (fresh
// fires are the default on spreading fire, SPEC section 11).
PlannerValues on_own_fire(std::string_view planner) {
  return with(testing::values_of(planner, "tuned"), {{"fresh_fire", "false"}});
}

// The state holds the tick: one cell and visited set is several states, and the table saves them.
TEST(QLearningDynamic, StatesHoldTheFireTickAndRoundTrip) {
  const auto field = forest8_fire(8, 2);
  QLearningPlanner q(field, on_own_fire("qlearning"), 1);
  q.train({300, 0}, {}, {});
  int late = 0;
  for (int r = 0; r < q.table().size(); ++r) late += q.table().state(r).tick > 0;
  EXPECT_GT(late, q.table().size() / 2);
  testing::expect_deterministic_and_round_trip(
      [&](std::uint64_t seed) { return std::make_unique<QLearningPlanner>(field, on_own_fire("qlearning"), seed); },
      300);
  QLearningPlanner timeless(field, with(on_own_fire("qlearning"), {{"fire_tick", "false"}}), 1);
  timeless.train({300, 0}, {}, {});
  for (int r = 0; r < timeless.table().size(); ++r) ASSERT_EQ(timeless.table().state(r).tick, 0);
}

// With the mask, the fire of the moment is masked too: no training flight ever collides.
TEST(QLearningDynamic, MaskedTrainingNeverFliesIntoTheSpreadingFire) {
  QLearningPlanner q(forest8_fire(16, 3), on_own_fire("qlearning"), 2);
  q.train({3000, 0}, {}, {});
  for (const TrainingRecord& r : q.records()) ASSERT_EQ(r.collisions, 0) << r.episode;
}

// The policy as learnt, without its shield: on these fires the shield cuts short flights whose
// way home closes in a few of its forecast's members (2-3 % at some steps of field 6's), which
// this field's realisation happens to leave open (tests/planners/way_home_shield_test.cpp).
PlannerValues unshielded_on_own_fire(std::string_view planner) {
  return with(on_own_fire(planner), {{"shield", "false"}});
}

std::unique_ptr<Planner> make_qlearning(std::shared_ptr<const Field> field, std::uint64_t seed) {
  return std::make_unique<QLearningPlanner>(std::move(field), unshielded_on_own_fire("qlearning"), seed);
}

// Fields where the best flight lands with several PoIs (on seeds 2 and 4 the fire cuts the base
// off within a few steps, and the paper's reward prefers visiting on without landing).
TEST(QLearningDynamic, TunedRescuesAtLeast95PercentOfTheBestFlight) {
  const AgainstBest r = against_best(5, 7, make_qlearning);
  EXPECT_GE(r.landed, 0.95 * r.best);
}

// Episode e of fresh_fire flies the realisation training_fire_seed(seed, e): its first episode
// is the first episode of a planner trained on that realisation alone.
TEST(QLearningDynamic, FreshFireFliesTheTrainingRealisationOfEachEpisode) {
  const auto field = forest8_fire(16, 4);
  const PlannerValues fresh = with(on_own_fire("qlearning"), {{"fresh_fire", "true"}, {"fire_pool", "0"}});
  QLearningPlanner q(field, fresh, 7);
  q.train({40, 0}, {}, {});
  const auto first = std::make_shared<const Field>(fire_realisation(*field, training_fire_seed(7, 0)));
  QLearningPlanner single(first, on_own_fire("qlearning"), 7);
  single.train({1, 0}, {}, {});
  EXPECT_EQ(q.records()[0].reward, single.records()[0].reward);
  EXPECT_EQ(q.records()[0].steps, single.records()[0].steps);
  // A pool of k realisations flies the first k as a fresh fire each would, compiled once.
  QLearningPlanner pooled(field, with(fresh, {{"fire_pool", "2"}}), 7);
  pooled.train({2, 0}, {}, {});
  for (int e = 0; e < 2; ++e) EXPECT_EQ(pooled.records()[e].reward, q.records()[e].reward) << e;
  // The realisations differ from episode to episode, and the planner's own fire is not among them.
  QLearningPlanner own(field, on_own_fire("qlearning"), 7);
  own.train({40, 0}, {}, {});
  double fresh_sum = 0, own_sum = 0;
  for (int e = 0; e < 40; ++e) {
    fresh_sum += q.records()[e].reward;
    own_sum += own.records()[e].reward;
  }
  EXPECT_NE(fresh_sum, own_sum);
}

TEST(QLearningDynamic, FreshFireChangesNothingOnAStaticField) {
  Scenario s = generate_preset_scenario(*find_preset("forest8"), {8, 4, 2}, 3);
  const auto field = std::make_shared<const Field>(s);
  QLearningPlanner a(field, on_own_fire("qlearning"), 1),
      b(field, with(on_own_fire("qlearning"), {{"fresh_fire", "true"}}), 1);
  a.train({2000, 0}, {}, {});
  b.train({2000, 0}, {}, {});
  EXPECT_EQ(greedy_actions(a), greedy_actions(b));
  EXPECT_EQ(a.table().size(), b.table().size());
}

// The GA's genes are flown on the spreading fire: masked decoding and the home policy keep out
// of it, and the flight lands with most of what any flight can rescue.
TEST(GaDynamic, FliesClearOfTheFireAndRescuesMostOfTheBest) {
  int learnt = 0, best = 0;
  for (std::uint64_t seed = 1; seed <= 2; ++seed) {
    const auto field = forest8_fire(8, seed);
    GaPlanner ga(field, unshielded_on_own_fire("ga"), seed);
    ga.train({300, 0}, {}, {});
    const Metrics m = replay(*field, greedy_actions(ga)).metrics;
    EXPECT_EQ(m.safety, 1.0);
    EXPECT_TRUE(m.returned);
    for (const TrainingRecord& r : ga.records()) ASSERT_EQ(r.collisions, 0);
    learnt += visited(*field, ga);
    best += testing::timed_brute_force_best(*field).visited;
  }
  EXPECT_GE(learnt, 0.8 * best) << learnt << " of " << best;
}

TEST(GaDynamic, FreshFireEvaluatesEachGenerationOnAnotherFire) {
  const auto field = forest8_fire(8, 5);
  const PlannerValues fresh = with(on_own_fire("ga"), {{"fresh_fire", "true"}, {"population", "20"}});
  testing::expect_deterministic_and_round_trip(
      [&](std::uint64_t seed) { return std::make_unique<GaPlanner>(field, fresh, seed); }, 20);
  GaPlanner a(field, fresh, 1), own(field, with(on_own_fire("ga"), {{"population", "20"}}), 1);
  a.train({20, 0}, {}, {});
  own.train({20, 0}, {}, {});
  EXPECT_FALSE(a.converged());
  ASSERT_EQ(a.records().size(), 20u);
  // Each record is the generation's fittest genome flown on that generation's fire: the rewards
  // are not the non-decreasing best-so-far of a single fire.
  bool dropped = false;
  for (std::size_t g = 1; g < a.records().size(); ++g) dropped |= a.records()[g].reward < a.records()[g - 1].reward;
  EXPECT_TRUE(dropped);
}

}  // namespace
}  // namespace farlab

namespace farlab {
namespace {

// Closed-loop on fires they never trained on, the learners keep out of the fire of that world.
TEST(LearnersDynamic, FlownOnAnotherFireTheyKeepOutOfIt) {
  const auto field = forest8_fire(16, 6);
  QLearningPlanner q(field, on_own_fire("qlearning"), 1);
  q.train({20000, 0}, {}, {});
  GaPlanner ga(field, on_own_fire("ga"), 1);
  ga.train({100, 0}, {}, {});
  for (std::uint64_t k = 1; k <= 10; ++k) {
    const Field world = fire_realisation(*field, field->scenario().dynamics->seed + k);
    for (const Planner* p : {static_cast<const Planner*>(&q), static_cast<const Planner*>(&ga)}) {
      const EpisodeRecord flight = greedy_episode(*p, world);
      EXPECT_EQ(flight.metrics.collisions, 0) << p->name() << " on realisation +" << k;
      EXPECT_EQ(replay(world, flight.actions).metrics, flight.metrics);
    }
  }
}

}  // namespace
}  // namespace farlab

namespace farlab {
namespace {

// On a static field time_bucket k puts steps / k in the state, saved and loaded with it.
TEST(QLearningTimeBucket, StatesHoldTheBucketOfStepsAndRoundTrip) {
  const auto field = std::make_shared<const Field>(generate_preset_scenario(*find_preset("forest8"), {8, 4, 2}, 3));
  const PlannerValues values = with(on_own_fire("qlearning"), {{"time_bucket", "10"}});
  QLearningPlanner q(field, values, 1);
  q.train({300, 0}, {}, {});
  int most = 0;
  for (int r = 0; r < q.table().size(); ++r) most = std::max(most, q.table().state(r).tick);
  EXPECT_GE(most, 3);
  EXPECT_LE(most, 182 / 10);
  testing::expect_deterministic_and_round_trip(
      [&](std::uint64_t seed) { return std::make_unique<QLearningPlanner>(field, values, seed); }, 300);
}

}  // namespace
}  // namespace farlab
