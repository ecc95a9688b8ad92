#include <gtest/gtest.h>

#include <cmath>

#include "planners/registry.h"
#include "sim/generation.h"
#include "sim/map_text.h"
#include "sim/random.h"
#include "sim/trajectory.h"

namespace farlab {
namespace {

// What every registered planner must do (OpenSpiel's RandomSimTest idea), at small budgets.
class Conformance : public ::testing::TestWithParam<std::string> {
 protected:
  static PlannerRegistry& registry() {
    static PlannerRegistry r = [] {
      PlannerRegistry made;
      register_builtin_planners(made);
      return made;
    }();
    return r;
  }
  // A 5x5 field with 3 PoIs, 2 fires and an obstacle.
  static std::shared_ptr<const Field> small_field() {
    GenerationRequest r;
    r.width = r.height = 5;
    r.counts = {3, 2, 1};
    r.seed = 4;
    return std::make_shared<const Field>(generate_scenario(r));
  }
  // An irregular 7x6 field: the straight way from the base to the PoIs on the right crosses a
  // no-fly strip, so a planner measuring distances through it flies into the strip and stays.
  static std::shared_ptr<const Field> irregular_field() {
    const FieldMap map = parse_map_text(
        "B..X..P\n"
        ".P.X...\n"
        "...X.F.\n"
        ".F.....\n"
        "XX..P.X\n"
        "XXX..XX\n",
        "irregular");
    return std::make_shared<const Field>(map_scenario(map, MapFormat::Text, "irregular", "irregular"));
  }
  static int budget(const std::string& name) {
    if (name == "qlearning") return 3000;
    if (name == "ga") return 40;
    return 300;
  }
  std::unique_ptr<Planner> trained(std::uint64_t seed) {
    auto p = registry().make(GetParam(), small_field(), seed);
    p->train({budget(GetParam()), 0}, {}, {});
    return p;
  }
};

// The mean reward of 200 episodes of uniformly random actions.
double random_policy_reward(const Field& f) {
  Rng rng(1);
  double total = 0;
  constexpr int kEpisodes = 200;
  for (int e = 0; e < kEpisodes; ++e) {
    EpisodeState s = start_episode(f);
    MetricsTracker t(f);
    while (!s.done()) t.record(s, step(f, s, static_cast<Action>(rng.below(kActionCount))));
    total += t.metrics(s).reward;
  }
  return total / kEpisodes;
}

TEST_P(Conformance, FliesLegalActionsToAnEnd) {
  const auto p = trained(1);
  const std::vector<Action> actions = greedy_actions(*p);
  ASSERT_FALSE(actions.empty());
  for (Action a : actions) EXPECT_LT(static_cast<int>(a), kActionCount);
  EXPECT_TRUE(replay(p->field(), actions).final_state.done());
}

TEST_P(Conformance, SameSeedSameTrajectoryAndRecords) {
  const auto a = trained(7), b = trained(7);
  EXPECT_EQ(greedy_actions(*a), greedy_actions(*b));
  ASSERT_EQ(a->records().size(), b->records().size());
  for (std::size_t i = 0; i < a->records().size(); ++i) {
    EXPECT_EQ(a->records()[i].reward, b->records()[i].reward) << i;
    EXPECT_EQ(a->records()[i].steps, b->records()[i].steps) << i;
  }
}

TEST_P(Conformance, SaveLoadRoundTrip) {
  const auto a = trained(3);
  auto b = registry().make(GetParam(), small_field(), 99);
  b->load(nlohmann::json::parse(a->save().dump()));
  EXPECT_EQ(greedy_actions(*b), greedy_actions(*a));
  EXPECT_EQ(b->parameters().to_json(), a->parameters().to_json());
}

TEST_P(Conformance, RecordsAreFiniteAndOnePerEpisode) {
  const auto p = trained(5);
  ASSERT_FALSE(p->records().empty());
  for (const TrainingRecord& r : p->records()) {
    EXPECT_TRUE(std::isfinite(r.reward));
    EXPECT_GT(r.steps, 0);
    EXPECT_EQ(r.extra.size(), p->extra_columns().size());
    for (double v : r.extra) EXPECT_FALSE(std::isinf(v));
  }
}

TEST_P(Conformance, BeatsAUniformlyRandomPolicy) {
  const auto p = trained(11);
  const Field& f = p->field();
  const double greedy = replay(f, greedy_actions(*p)).metrics.reward;
  EXPECT_GT(greedy, random_policy_reward(f));
}

TEST_P(Conformance, FliesAnIrregularFieldBetterThanChance) {
  auto p = registry().make(GetParam(), irregular_field(), 13);
  // A2C's policy gradient lands at once after 300 episodes on this wider field; by 1500 it flies.
  p->train({GetParam() == "a2c" ? 1500 : budget(GetParam()), 0}, {}, {});
  const Field& f = p->field();
  const Replay flight = replay(f, greedy_actions(*p));
  EXPECT_TRUE(flight.final_state.done());
  for (Cell c : flight.cells) EXPECT_NE(f.kind(f.index(c)), CellKind::NoFly) << to_string(c);
  EXPECT_GT(flight.metrics.reward, random_policy_reward(f));
  // The planners that know the map find the whole route around the strip.
  if (GetParam() == "oracle" || GetParam() == "ga") {
    EXPECT_EQ(flight.metrics.coverage, 1.0);
    EXPECT_TRUE(flight.metrics.returned);
  }
}

TEST_P(Conformance, StopsWhenAsked) {
  auto p = registry().make(GetParam(), small_field(), 2);
  std::stop_source stop;
  stop.request_stop();
  p->train({budget(GetParam()), 0}, {}, stop.get_token());
  EXPECT_LE(p->records().size(), 1u);
}

TEST_P(Conformance, ParametersRoundTripThroughText) {
  auto p = registry().make(GetParam(), small_field(), 2);
  for (const auto& e : p->parameters().entries()) p->parameters().set(e.name, ParameterTable::text(e));
  EXPECT_THROW(p->parameters().set("no_such_parameter", "1"), std::invalid_argument);
}

std::vector<std::string> registered_names() {
  PlannerRegistry r;
  register_builtin_planners(r);
  std::vector<std::string> names;
  for (const PlannerInfo& p : r.all()) names.push_back(p.name);
  return names;
}

INSTANTIATE_TEST_SUITE_P(EveryPlanner, Conformance, ::testing::ValuesIn(registered_names()),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace farlab
