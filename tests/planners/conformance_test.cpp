#include <gtest/gtest.h>

#include <cmath>

#include "planners/registry.h"
#include "sim/generation.h"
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
  Rng rng(1);
  double random_total = 0;
  constexpr int kEpisodes = 200;
  for (int e = 0; e < kEpisodes; ++e) {
    EpisodeState s = start_episode(f);
    MetricsTracker t(f);
    while (!s.done()) t.record(s, step(f, s, static_cast<Action>(rng.below(kActionCount))));
    random_total += t.metrics(s).reward;
  }
  EXPECT_GT(greedy, random_total / kEpisodes);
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
