#include <gtest/gtest.h>

#include <cmath>

#include "planners/registry.h"
#include "sim/generation.h"
#include "sim/map_text.h"
#include "sim/random.h"
#include "sim/trajectory.h"
#include "tests/planners/builtin_values.h"

namespace farlab {
namespace {

// What every registered planner must do (OpenSpiel's RandomSimTest idea), at small budgets.
class Conformance : public ::testing::TestWithParam<std::string> {
 protected:
  static const PlannerRegistry& registry() { return testing::builtin_registry(); }
  const PlannerInfo& info() const { return registry().at(GetParam()); }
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
  // The planners that plan rather than learn: their training is one flight, one record.
  static bool plans(const std::string& name) { return name == "oracle" || name == "mpc" || name == "generalist"; }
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
  EXPECT_EQ(b->values(), a->values());
  // State saved with other values is refused, not loaded into a planner of another shape.
  PlannerValues other = a->values();
  const ParameterSpec& first = other.spec().front();
  const std::string now = PlannerValues::text(other.values().front());
  if (std::holds_alternative<bool>(first.default_value))
    other.set(first.name, now == "true" ? "false" : "true");
  else
    other.set(first.name, PlannerValues::text(now == PlannerValues::text(first.max) ? first.min : first.max));
  ASSERT_NE(other, a->values());
  nlohmann::json saved = a->save();
  saved["parameters"] = other.to_json();
  EXPECT_THROW(b->load(saved), std::invalid_argument);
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
  const EpisodeRecord flight = greedy_episode(*p);
  EXPECT_TRUE(flight.final_state.done());
  for (Cell c : flight.cells) EXPECT_NE(f.kind(f.index(c)), CellKind::NoFly) << to_string(c);
  EXPECT_GT(flight.metrics.reward, random_policy_reward(f));
  // The planners that know the map find the whole route around the strip.
  if (plans(GetParam()) || GetParam() == "ga") {
    EXPECT_EQ(flight.metrics.coverage, 1.0);
    EXPECT_TRUE(flight.metrics.returned);
  }
}

TEST_P(Conformance, StopsWhenAskedWithoutAnotherEpisode) {
  {
    auto p = registry().make(GetParam(), small_field(), 2);
    std::stop_source stop;
    stop.request_stop();
    p->train({budget(GetParam()), 0}, {}, stop.get_token());
    // A planner's training is one planning step, which a stop does not cut.
    EXPECT_EQ(p->records().size(), plans(GetParam()) ? 1u : 0u);
  }
  auto p = registry().make(GetParam(), small_field(), 2);
  std::stop_source stop;
  int calls = 0, after_stop = 0;
  p->train(
      {budget(GetParam()), 0},
      [&](const TrainingProgress& pr) {
        ++calls;
        if (stop.stop_requested()) ++after_stop;
        if (pr.episode == 2) stop.request_stop();
      },
      stop.get_token());
  EXPECT_EQ(after_stop, 0);
  EXPECT_EQ(p->records().size(), static_cast<std::size_t>(calls));
  EXPECT_EQ(calls, plans(GetParam()) ? 1 : 2);
}

// Episodes are counted over the planner's life, the same for every planner: a second train()
// goes on from the first's, in its records and in its progress (planners/training_run.h).
TEST_P(Conformance, CountsEpisodesOverItsLife) {
  auto p = registry().make(GetParam(), small_field(), 3);
  std::vector<int> episodes, totals;
  const auto progress = [&](const TrainingProgress& pr) {
    episodes.push_back(pr.episode);
    totals.push_back(pr.total_episodes);
    ASSERT_NE(pr.last, nullptr);
    EXPECT_EQ(pr.last->episode, pr.episode);
  };
  p->train({2, 0}, progress, {});
  p->train({3, 0}, progress, {});
  if (plans(GetParam())) {  // one flight a call
    EXPECT_EQ(episodes, (std::vector<int>{1, 2}));
    EXPECT_EQ(totals, (std::vector<int>{1, 2}));
  } else {
    EXPECT_EQ(episodes, (std::vector<int>{1, 2, 3, 4, 5}));
    EXPECT_EQ(totals, (std::vector<int>{2, 2, 5, 5, 5}));
  }
  for (std::size_t i = 0; i < p->records().size(); ++i) EXPECT_EQ(p->records()[i].episode, static_cast<int>(i) + 1);
}

// What a reader of a result needs to tell learning from search (issue 25): a preset says what it
// adds to the paper's algorithm, or that it is not a learner.
TEST_P(Conformance, EveryPresetSaysWhatItAddsToThePapersAlgorithm) {
  for (const PlannerPreset& preset : info().presets) EXPECT_GE(preset.description.size(), 40u) << preset.name;
}

TEST_P(Conformance, ParametersRoundTripThroughTextAndJson) {
  for (const PlannerPreset& preset : info().presets) {
    SCOPED_TRACE(preset.name);
    const PlannerValues values = info().values(preset.name);
    EXPECT_EQ(values.planner(), GetParam());
    EXPECT_EQ(values.preset(), preset.name);
    ASSERT_EQ(values.values().size(), info().parameters->size());
    // A preset is its changes on top of the defaults, and nothing else.
    for (std::size_t i = 0; i < values.spec().size(); ++i) {
      const ParameterSpec& s = values.spec()[i];
      bool changed = false;
      for (const auto& [name, value] : preset.changes)
        if (name == s.name) changed = true;
      if (!changed) {
        EXPECT_EQ(values.values()[i], s.default_value) << s.name;
      }
      EXPECT_EQ(values.values()[i].index(), s.default_value.index()) << s.name;
    }
    PlannerValues by_text = info().values(preset.name == info().presets.front().name ? info().presets.back().name
                                                                                     : info().presets.front().name);
    for (std::size_t i = 0; i < values.spec().size(); ++i)
      by_text.set_assignment(values.spec()[i].name + "=" + PlannerValues::text(values.values()[i]));
    EXPECT_EQ(by_text.values(), values.values());
    PlannerValues by_json = info().values(preset.name);
    by_json.from_json(nlohmann::json::parse(values.to_json().dump()));
    EXPECT_EQ(by_json, values);
    const auto planner = registry().make(small_field(), values, 2);
    EXPECT_EQ(planner->values(), values);
    EXPECT_EQ(planner->preset(), preset.name);
  }
  PlannerValues v = info().values();
  EXPECT_THROW(v.set("no_such_parameter", "1"), std::invalid_argument);
  const ParameterSpec& last = v.spec().back();
  if (!std::holds_alternative<bool>(last.default_value)) {
    EXPECT_THROW(v.set(last.name, PlannerValues::text(ParameterValue(last.max + 1))), std::invalid_argument);
  }
  EXPECT_THROW(info().values("no_such_preset"), std::invalid_argument);
  EXPECT_EQ(v, info().values());  // a rejected value changes nothing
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
