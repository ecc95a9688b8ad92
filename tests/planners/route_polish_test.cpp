#include "planners/qlearning/route_polish.h"

#include <gtest/gtest.h>

#include "planners/qlearning/qlearning_planner.h"
#include "sim/generation.h"
#include "sim/trajectory.h"
#include "tests/planners/brute_force.h"
#include "tests/planners/builtin_values.h"
#include "tests/sim/ascii_field.h"

namespace farlab {
namespace {

std::vector<Action> actions_of(std::string_view letters) {
  std::vector<Action> out;
  for (char c : letters) out.push_back(*action_from_letter(std::string_view(&c, 1)));
  return out;
}

// Four corners of a 5x5 field round a block of obstacles, flown crosswise: base, top right,
// bottom left, bottom right, base (24 moves). Reversing the last two (one 2-opt move) flies
// round the edge in 16.
TEST(RoutePolish, UncrossesAFlightByOneTwoOptMove) {
  const Field field(testing::ascii_field({"B...P", ".OOO.", ".OOO.", ".OOO.", "P...P"}));
  const FlightPaths paths(field);
  const std::vector<Action> crossing = actions_of("EEEEWWWWSSSSEEEENNNNWWWWL");
  const FlownFlight before = fly_flight(field, crossing);
  ASSERT_TRUE(before.landed);
  EXPECT_EQ(before.poi_order, (std::vector<int>{0, 1, 2}));

  Rng rng(1);
  const FlownFlight after = polish_flight(field, paths, crossing, {1000, 0}, rng);
  EXPECT_TRUE(after.landed);
  EXPECT_EQ(after.poi_order, (std::vector<int>{0, 2, 1}));
  EXPECT_EQ(after.actions.size(), 17u);  // 16 moves and the landing: brute force's best
  EXPECT_EQ(static_cast<int>(after.actions.size()), testing::brute_force_best(field).steps);
  EXPECT_NEAR(after.reward - before.reward, 8 * 0.15 / 25, 1e-12);  // 8 moves fewer at r_pow each
}

// A flight that leaves a PoI out although the battery carries it: one insertion takes it.
TEST(RoutePolish, TakesALeftOutPoiByOneInsertion) {
  const Field field(testing::ascii_field({"B.P", "...", "P.."}));
  const FlightPaths paths(field);
  const std::vector<Action> one = actions_of("EEWWL");
  Rng rng(1);
  const FlownFlight after = polish_flight(field, paths, one, {1000, 0}, rng);
  EXPECT_TRUE(after.landed);
  EXPECT_EQ(after.poi_order.size(), 2u);
  EXPECT_EQ(static_cast<int>(after.actions.size()), testing::brute_force_best(field).steps);
  EXPECT_GT(after.reward, fly_flight(field, one).reward + 2.0);  // r_end pays 2 per PoI
}

// With a battery for 10 moves, a flight for the far PoI (7 moves out, 7 back, meeting a near
// one on the way) runs out; dropping the far PoI and inserting the other near one lands with both.
TEST(RoutePolish, DropsAFarPoiForANearOneWhenTheBatteryBinds) {
  Params p;
  p.CE = 11 * p.E_base + 2 * p.alpha;  // 10 moves and 2 visits leave one step's charge
  const Field field(testing::ascii_field({"B.P..", "P....", ".....", "....P"}, p));
  const FlightPaths paths(field);
  const std::vector<Action> far = actions_of("EEEESSSNNNWWWWL");
  ASSERT_FALSE(fly_flight(field, far).landed);
  Rng rng(1);
  const FlownFlight after = polish_flight(field, paths, far, {1000, 0}, rng);
  EXPECT_TRUE(after.landed);
  EXPECT_EQ(after.poi_order.size(), 2u);
  EXPECT_EQ(static_cast<int>(after.actions.size()), testing::brute_force_best(field).steps);
  EXPECT_GT(after.reward, fly_flight(field, far).reward + 4.0);  // r_end 2 per PoI
}

TEST(RoutePolish, NeverReturnsALowerRewardThanItsStart) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const Field field(generate_preset_scenario(*find_preset("forest8"), {16, 8, 4}, seed));
    const FlightPaths paths(field);
    // A poor start: straight home and land; and a flight that wanders off until the battery ends.
    for (const std::vector<Action>& start : {actions_of("L"), std::vector<Action>(400, Action::East)}) {
      Rng rng(1);
      const FlownFlight after = polish_flight(field, paths, start, {5000, 20}, rng);
      EXPECT_GE(after.reward, fly_flight(field, start).reward);
      const EpisodeRecord flown = replay(field, after.actions);
      EXPECT_TRUE(flown.metrics.returned);
      EXPECT_EQ(flown.metrics.collisions, 0);
      EXPECT_DOUBLE_EQ(flown.metrics.reward, after.reward);
    }
  }
}

PlannerValues tuned_with(std::string_view name, std::string_view value) {
  PlannerValues v = testing::values_of("qlearning", "tuned");
  v.set(name, value);
  return v;
}

std::shared_ptr<const Field> forest8(std::uint64_t seed) {
  return std::make_shared<const Field>(generate_preset_scenario(*find_preset("forest8"), {16, 8, 4}, seed));
}

// Trained too briefly to find the best route, the learner's flight is improved by polish; the
// policy flies the polished flight, which lands, never collides and earns at least as much.
TEST(QLearningPolish, PolishedPolicyLandsAndEarnsAtLeastTheTablesFlight) {
  int improved = 0;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    SCOPED_TRACE(seed);
    const auto field = forest8(seed);
    QLearningPlanner plain(field, tuned_with("polish", "false"), seed);
    QLearningPlanner polished(field, testing::values_of("qlearning", "tuned"), seed);
    plain.train({3000, 0}, {}, {});
    polished.train({3000, 0}, {}, {});
    EXPECT_TRUE(plain.flight().empty());
    const EpisodeRecord table = greedy_episode(plain), policy = greedy_episode(polished);
    EXPECT_EQ(policy.actions, polished.flight());
    EXPECT_TRUE(policy.metrics.returned);
    EXPECT_EQ(policy.metrics.collisions, 0);
    EXPECT_GE(policy.metrics.reward, table.metrics.reward);
    EXPECT_GE(policy.metrics.coverage, table.metrics.coverage);
    improved += policy.metrics.reward > table.metrics.reward;
  }
  EXPECT_EQ(improved, 3);
}

TEST(QLearningPolish, SameSeedSameFlight) {
  const auto field = forest8(4);
  QLearningPlanner a(field, testing::values_of("qlearning", "tuned"), 7),
      b(field, testing::values_of("qlearning", "tuned"), 7);
  a.train({2000, 0}, {}, {});
  b.train({2000, 0}, {}, {});
  EXPECT_FALSE(a.flight().empty());
  EXPECT_EQ(a.flight(), b.flight());
  EXPECT_EQ(a.table().size(), b.table().size());
}

TEST(QLearningPolish, SavedFlightAndEpisodesComeBack) {
  const auto field = forest8(5);
  QLearningPlanner trained(field, testing::values_of("qlearning", "tuned"), 2);
  trained.train({2000, 0}, {}, {});
  const nlohmann::json saved = trained.save();
  ASSERT_TRUE(saved.contains("flight"));

  QLearningPlanner loaded(field, testing::values_of("qlearning", "tuned"), 9);
  loaded.load(saved);
  EXPECT_EQ(loaded.flight(), trained.flight());
  EXPECT_EQ(greedy_actions(loaded), greedy_actions(trained));
  EXPECT_EQ(loaded.episodes_trained(), 2000);
  EXPECT_EQ(loaded.save()["episodes_trained"], 2000);

  // Files from before polish hold no flight: the table flies.
  nlohmann::json old = saved;
  old.erase("flight");
  QLearningPlanner from_old(field, testing::values_of("qlearning", "tuned"), 9);
  from_old.load(old);
  EXPECT_TRUE(from_old.flight().empty());
  EXPECT_EQ(from_old.episodes_trained(), 2000);
}

TEST(QLearningPolish, LoadRefusesPoisTheFieldDoesNotHave) {
  const auto field = forest8(5);
  QLearningPlanner trained(field, testing::values_of("qlearning", "tuned"), 2);
  trained.train({200, 0}, {}, {});
  nlohmann::json saved = trained.save();
  saved["q"][0][1][0] = std::uint64_t{1} << 20;  // PoI 20 of a field with 16
  QLearningPlanner loaded(field, testing::values_of("qlearning", "tuned"), 2);
  try {
    loaded.load(saved);
    FAIL() << "loaded a state with PoI 20 visited";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "qlearning: a saved state has PoI 20 visited, but the field has 16 PoIs");
  }
  saved = trained.save();
  saved["flight"] = {"E", "X"};
  EXPECT_THROW(loaded.load(saved), std::invalid_argument);
}

// Pinned once: any change to the search, its flights or its replay through Eq. 15 shows here
// (the table's own training is pinned by QLearning.GoldenTrajectory on the same field).
TEST(QLearningPolish, GoldenPolishedFlight) {
  const auto field = std::make_shared<const Field>(generate_preset_scenario(*find_preset("forest8"), {8, 4, 2}, 3));
  QLearningPlanner q(field, testing::values_of("qlearning", "tuned"), 1);
  q.train({20000, 0}, {}, {});
  std::string letters;
  for (Action a : q.flight()) letters += action_letter(a);
  EXPECT_EQ(letters, "SEESSSSWWSSNENEENNNEEEENNWWWWWWWL");  // the table flies 37 steps
  EXPECT_EQ(q.table().size(), 6418);
}

// Pinned with the code before polish existed: paper trains and flies as it did.
TEST(QLearningPolish, PaperPresetUnchanged) {
  const auto field = std::make_shared<const Field>(generate_preset_scenario(*find_preset("forest8"), {8, 4, 2}, 3));
  QLearningPlanner q(field, testing::values_of("qlearning", "paper"), 1);
  q.train({20000, 0}, {}, {});
  long steps = 0, visited = 0;
  for (const TrainingRecord& r : q.records()) {
    steps += r.steps;
    visited += r.visited;
  }
  EXPECT_EQ(steps, 126964);
  EXPECT_EQ(visited, 21228);
  EXPECT_EQ(q.table().size(), 2107);
  EXPECT_TRUE(q.flight().empty());
  const std::vector<Action> expected = actions_of("EWL");
  EXPECT_EQ(greedy_actions(q), expected);
}

}  // namespace
}  // namespace farlab
