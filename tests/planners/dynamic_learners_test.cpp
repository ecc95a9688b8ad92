// Q-learning and the GA on spreading fire (SPEC section 7): the fire tick in the state, training
// on fresh fires, and the flights against the best any flight can do.
#include <gtest/gtest.h>

#include <cstdio>

#include "planners/ga/ga_planner.h"
#include "planners/qlearning/qlearning_planner.h"
#include "sim/fire_realisation.h"
#include "sim/generation.h"
#include "sim/trajectory.h"
#include "tests/planners/timed_brute_force.h"
#include "tests/planners/builtin_values.h"
#include "tests/planners/planner_checks.h"

namespace farlab {
namespace {

// A Forest8 row with the fire of docs/dynamics.md: a tick every 5 steps, p_burn 0.3, wind to SE at 5 m/s.
std::shared_ptr<const Field> forest8_fire(int pois, std::uint64_t seed) {
  const Preset& preset = *find_preset("forest8");
  Configuration row = preset.configurations.front();
  for (const Configuration& c : preset.configurations)
    if (c.pois == pois) row = c;
  Scenario s = generate_preset_scenario(preset, row, seed);
  s.dynamics = Dynamics{5, 0.3, Wind::SE, 5.0, seed + 6, false};
  return std::make_shared<const Field>(std::move(s));
}

// PoIs visited by the planner's greedy flight (coverage, SPEC section 3: landed or not).
int visited(const Field& field, const Planner& planner) {
  return static_cast<int>(std::lround(replay(field, greedy_actions(planner)).metrics.coverage * field.poi_count()));
}

PlannerValues with(PlannerValues values, std::initializer_list<std::pair<const char*, const char*>> set) {
  for (auto [name, value] : set) values.set(name, value);
  return values;
}

// The state holds the tick: one cell and visited set is several states, and the table saves them.
TEST(QLearningDynamic, StatesHoldTheFireTickAndRoundTrip) {
  const auto field = forest8_fire(8, 2);
  QLearningPlanner q(field, testing::values_of("qlearning", "tuned"), 1);
  q.train({300, 0}, {}, {});
  int late = 0;
  for (int r = 0; r < q.table().size(); ++r) late += q.table().state(r).tick > 0;
  EXPECT_GT(late, q.table().size() / 2);
  testing::expect_deterministic_and_round_trip(
      [&](std::uint64_t seed) {
        return std::make_unique<QLearningPlanner>(field, testing::values_of("qlearning", "tuned"), seed);
      },
      300);
  QLearningPlanner timeless(field, with(testing::values_of("qlearning", "tuned"), {{"fire_tick", "false"}}), 1);
  timeless.train({300, 0}, {}, {});
  for (int r = 0; r < timeless.table().size(); ++r) ASSERT_EQ(timeless.table().state(r).tick, 0);
}

// With the mask, the fire of the moment is masked too: no training flight ever collides.
TEST(QLearningDynamic, MaskedTrainingNeverFliesIntoTheSpreadingFire) {
  QLearningPlanner q(forest8_fire(16, 3), testing::values_of("qlearning", "tuned"), 2);
  q.train({3000, 0}, {}, {});
  for (const TrainingRecord& r : q.records()) ASSERT_EQ(r.collisions, 0) << r.episode;
}

// A planner's PoIs visited against the best flight that lands, by brute force (exact on these
// fields), summed over Forest8 fields with 16 PoIs and seeds `first`..`last`: visited on any
// flight (the paper's reward pays visits whether or not the UAV comes back), visited on the
// flights that land, and the best; one line per field.
struct AgainstBest {
  int visited = 0, landed = 0, best = 0;
};

template <class MakePlanner>
AgainstBest against_best(std::uint64_t first, std::uint64_t last, const MakePlanner& make) {
  AgainstBest sum;
  for (std::uint64_t seed = first; seed <= last; ++seed) {
    const auto field = forest8_fire(16, seed);
    const std::unique_ptr<Planner> planner = make(field, seed);
    planner->train({}, {}, {});
    const Metrics m = replay(*field, greedy_actions(*planner)).metrics;
    const testing::BruteForceBest b = testing::timed_brute_force_best(*field);
    const int v = visited(*field, *planner);
    std::printf("field %llu: %d visited (steps %d, lost %d, SR %.3f, returned %d), best %d (steps %d)\n",
                static_cast<unsigned long long>(seed), v, m.steps, m.lost, m.safety, m.returned, b.visited, b.steps);
    sum.visited += v;
    sum.landed += m.returned ? v : 0;
    sum.best += b.visited;
  }
  std::printf("total: visited %d, on flights that land %d, best %d\n", sum.visited, sum.landed, sum.best);
  return sum;
}

std::unique_ptr<Planner> make_qlearning(std::shared_ptr<const Field> field, std::uint64_t seed) {
  return std::make_unique<QLearningPlanner>(std::move(field), testing::values_of("qlearning", "tuned"), seed);
}

// Fields where the best flight lands with several PoIs (on seeds 2 and 4 the fire cuts the base
// off within a few steps, and the paper's reward prefers visiting on without landing).
TEST(QLearningDynamic, TunedRescuesAtLeast95PercentOfTheBestFlight) {
  const AgainstBest r = against_best(5, 7, make_qlearning);
  EXPECT_GE(r.landed, 0.95 * r.best);
}

// The measurements of docs/planners.md, 20 fields (run with --gtest_also_run_disabled_tests).
TEST(QLearningDynamic, DISABLED_TunedAndItsAblationsAgainstTheBestFlightOn20Fields) {
  const AgainstBest r = against_best(1, 20, make_qlearning);
  EXPECT_GE(r.visited, 0.95 * r.best);
  against_best(1, 20, [](std::shared_ptr<const Field> field, std::uint64_t seed) {
    return std::make_unique<QLearningPlanner>(
        std::move(field), with(testing::values_of("qlearning", "tuned"), {{"fire_tick", "false"}}), seed);
  });
}

TEST(GaDynamic, DISABLED_TunedAgainstTheBestFlightOn20Fields) {
  against_best(1, 20, [](std::shared_ptr<const Field> field, std::uint64_t seed) {
    return std::make_unique<GaPlanner>(std::move(field), testing::values_of("ga", "tuned"), seed);
  });
}

// Episode e of fresh_fire flies the realisation training_fire_seed(seed, e): its first episode
// is the first episode of a planner trained on that realisation alone.
TEST(QLearningDynamic, FreshFireFliesTheTrainingRealisationOfEachEpisode) {
  const auto field = forest8_fire(16, 4);
  const PlannerValues fresh = with(testing::values_of("qlearning", "tuned"), {{"fresh_fire", "true"}});
  QLearningPlanner q(field, fresh, 7);
  q.train({40, 0}, {}, {});
  const auto first = std::make_shared<const Field>(fire_realisation(*field, training_fire_seed(7, 0)));
  QLearningPlanner single(first, testing::values_of("qlearning", "tuned"), 7);
  single.train({1, 0}, {}, {});
  EXPECT_EQ(q.records()[0].reward, single.records()[0].reward);
  EXPECT_EQ(q.records()[0].steps, single.records()[0].steps);
  // A pool of k realisations flies the first k as a fresh fire each would, compiled once.
  QLearningPlanner pooled(field, with(fresh, {{"fire_pool", "2"}}), 7);
  pooled.train({2, 0}, {}, {});
  for (int e = 0; e < 2; ++e) EXPECT_EQ(pooled.records()[e].reward, q.records()[e].reward) << e;
  // The realisations differ from episode to episode, and the planner's own fire is not among them.
  QLearningPlanner own(field, testing::values_of("qlearning", "tuned"), 7);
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
  QLearningPlanner a(field, testing::values_of("qlearning", "tuned"), 1),
      b(field, with(testing::values_of("qlearning", "tuned"), {{"fresh_fire", "true"}}), 1);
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
    GaPlanner ga(field, testing::values_of("ga", "tuned"), seed);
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
  const PlannerValues fresh = with(testing::values_of("ga", "tuned"), {{"fresh_fire", "true"}, {"population", "20"}});
  testing::expect_deterministic_and_round_trip(
      [&](std::uint64_t seed) { return std::make_unique<GaPlanner>(field, fresh, seed); }, 20);
  GaPlanner a(field, fresh, 1), own(field, with(testing::values_of("ga", "tuned"), {{"population", "20"}}), 1);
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
  QLearningPlanner q(field, testing::values_of("qlearning", "tuned"), 1);
  q.train({20000, 0}, {}, {});
  GaPlanner ga(field, testing::values_of("ga", "tuned"), 1);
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

// The robustness measurement of docs/planners.md: trained on the field's fire or on fresh fires,
// flown closed-loop on 50 realisations it never saw (the field's fire seed + 1 .. + 50).
TEST(LearnersDynamic, DISABLED_FreshFireAgainstOneFireOnUnseenFires) {
  for (const char* fresh : {"false", "true"}) {
    double coverage = 0, lost = 0, returned = 0;
    int flights = 0;
    for (std::uint64_t seed = 1; seed <= 10; ++seed) {
      const auto field = forest8_fire(16, seed);
      QLearningPlanner q(
          field, with(testing::values_of("qlearning", "tuned"), {{"fresh_fire", fresh}, {"fire_pool", "1000"}}), seed);
      q.train({}, {}, {});
      for (std::uint64_t k = 1; k <= 50; ++k) {
        const Metrics m = greedy_episode(q, fire_realisation(*field, field->scenario().dynamics->seed + k)).metrics;
        coverage += m.coverage;
        lost += m.lost;
        returned += m.returned;
        ++flights;
      }
    }
    std::printf("fresh_fire=%s: %d flights, coverage %.4f, lost %.3f, returned %.3f\n", fresh, flights,
                coverage / flights, lost / flights, returned / flights);
  }
}

}  // namespace
}  // namespace farlab

namespace farlab {
namespace {

// On a static field time_bucket k puts steps / k in the state, saved and loaded with it.
TEST(QLearningTimeBucket, StatesHoldTheBucketOfStepsAndRoundTrip) {
  const auto field = std::make_shared<const Field>(generate_preset_scenario(*find_preset("forest8"), {8, 4, 2}, 3));
  const PlannerValues values = with(testing::values_of("qlearning", "tuned"), {{"time_bucket", "10"}});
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
