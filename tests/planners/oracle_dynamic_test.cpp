#include <gtest/gtest.h>

#include "planners/oracle/oracle_planner.h"
#include "planners/oracle/timed_route.h"
#include "sim/generation.h"
#include "sim/random.h"
#include "sim/trajectory.h"
#include "tests/planners/builtin_values.h"
#include "tests/planners/timed_brute_force.h"

namespace farlab {
namespace {

// A small random field whose fire spreads: 4x4..6x6, 2-5 PoIs, every 1-3, p_burn 0.2-0.8,
// wind on every other field, a tight battery on every third.
Scenario random_dynamic_field(int trial, Rng& rng) {
  GenerationRequest r;
  r.width = 4 + static_cast<int>(rng.below(3));
  r.height = 4 + static_cast<int>(rng.below(3));
  r.counts.pois = 2 + static_cast<int>(rng.below(4));
  r.counts.fires = 1 + static_cast<int>(rng.below(2));
  r.counts.obstacles = static_cast<int>(rng.below(3));
  r.seed = static_cast<std::uint64_t>(trial);
  if (trial % 3 == 0) r.params.CE = 0.055 * (8 + static_cast<double>(rng.below(16)));
  Scenario s = generate_scenario(r);
  Dynamics d;
  d.every = 1 + static_cast<int>(rng.below(3));
  d.p_burn = 0.2 + 0.6 * static_cast<double>(rng.below(1000)) / 999.0;
  if (trial % 2) {
    d.wind_to = static_cast<Wind>(rng.below(kWindCount));
    d.wind_speed = 1.0 + static_cast<double>(rng.below(8));
  }
  d.seed = rng.below(1000000);
  s.dynamics = d;
  return s;
}

struct Flown {
  Metrics metrics;
  bool exact = false;
  std::vector<Action> actions;
};

Flown fly(const Scenario& s, std::string_view preset, std::vector<std::string> settings = {}) {
  PlannerValues values = testing::values_of("oracle", preset);
  for (const std::string& setting : settings) values.set_assignment(setting);
  OraclePlanner oracle(std::make_shared<const Field>(s), values, 1);
  oracle.train({}, {}, {});
  return {replay(oracle.field(), greedy_actions(oracle)).metrics, oracle.exact(), greedy_actions(oracle)};
}

int visited(const Metrics& m, const Field& f) { return static_cast<int>(std::lround(m.coverage * f.poi_count())); }

TEST(OracleDynamic, EqualsTimeExpandedBruteForce) {
  Rng rng(13);
  int lost_fields = 0, static_plan_worse = 0, windy = 0;
  for (int trial = 0; trial < 120; ++trial) {
    const Scenario s = random_dynamic_field(trial, rng);
    SCOPED_TRACE(s.name + " every " + std::to_string(s.dynamics->every) + " p_burn " +
                 std::to_string(s.dynamics->p_burn) + " fire seed " + std::to_string(s.dynamics->seed));
    const Field field(s);
    const testing::BruteForceBest best = testing::timed_brute_force_best(field);
    const Flown oracle = fly(s, "best");
    EXPECT_TRUE(oracle.exact);
    EXPECT_TRUE(oracle.metrics.returned);
    EXPECT_EQ(oracle.metrics.collisions, 0);
    EXPECT_EQ(visited(oracle.metrics, field), best.visited);
    EXPECT_EQ(oracle.metrics.steps, best.steps);
    lost_fields += oracle.metrics.lost > 0;
    windy += s.dynamics->wind_speed > 0;
    // The plan on the fire of the start, flown as it is (the behaviour before spreading fire).
    const Flown blind = fly(s, "best", {"forecast=false"});
    EXPECT_FALSE(blind.exact);
    static_plan_worse += visited(blind.metrics, field) < best.visited || blind.metrics.collisions > 0 ||
                         !blind.metrics.returned || blind.metrics.steps > best.steps;
  }
  // The fields put the fire at stake: PoIs lost, and a plan blind to the spread falls short.
  EXPECT_GE(lost_fields, 45);
  EXPECT_GE(static_plan_worse, 80);
  EXPECT_EQ(windy, 60);
  RecordProperty("fields_with_lost_pois", lost_fields);
  RecordProperty("static_plan_worse", static_plan_worse);
}

TEST(OracleDynamic, HeuristicNeverBeatsExactAndStaysClose) {
  int total_exact = 0, total_heuristic = 0, worse = 0;
  for (std::uint64_t seed = 0; seed < 12; ++seed) {
    GenerationRequest r;
    r.width = r.height = 10;
    r.counts = {12 + static_cast<int>(seed % 5), 4, 6};
    r.seed = seed;
    Scenario s = generate_scenario(r);
    s.dynamics = Dynamics{.every = 3 + static_cast<int>(seed % 4), .p_burn = 0.3, .seed = seed};
    const Field field(s);
    const EpisodeState start = start_episode(field);
    const std::span<const int> realisation = field.fire().arrival_ticks();
    const TimedProblem problem(Present(field, start), {realisation.begin(), realisation.end()});
    ASSERT_LE(problem.candidate_count(), kMaxTimedExactPois);
    const TimedRoute exact = exact_timed_route(problem, false);
    const TimedRoute heuristic = heuristic_timed_route(problem, false);
    EXPECT_FALSE(heuristic.better_than(exact)) << seed;
    total_exact += static_cast<int>(exact.order.size());
    total_heuristic += static_cast<int>(heuristic.order.size());
    worse += exact.better_than(heuristic);
  }
  EXPECT_GE(total_heuristic, 0.95 * total_exact);
  RecordProperty("heuristic_worse_fields", worse);
  RecordProperty("exact_visits", total_exact);
  RecordProperty("heuristic_visits", total_heuristic);
}

TEST(OracleDynamic, ReplanAndPriorityNeverCollideAndNeverBeatTheForecast) {
  Rng rng(31);
  int replan_behind = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const Scenario s = random_dynamic_field(trial, rng);
    SCOPED_TRACE(s.name);
    const Field field(s);
    const Flown oracle = fly(s, "best");
    for (std::string_view preset : {"replan", "priority"}) {
      const Flown crew = fly(s, preset);
      EXPECT_FALSE(crew.exact) << preset;
      EXPECT_EQ(crew.metrics.collisions, 0) << preset;
      // Without a forecast the fire may close the way home; a flight that lands is never better.
      if (crew.metrics.returned) {
        EXPECT_LE(visited(crew.metrics, field), visited(oracle.metrics, field)) << preset;
      }
      if (crew.metrics.returned && visited(crew.metrics, field) == visited(oracle.metrics, field)) {
        EXPECT_GE(crew.metrics.steps, oracle.metrics.steps) << preset;
      }
      // The plan's own worth: the shield, on by default, brings many such flights home.
      if (preset == "replan") {
        const Flown plan = fly(s, preset, {"shield=false"});
        replan_behind += visited(plan.metrics, field) < visited(oracle.metrics, field) || !plan.metrics.returned;
      }
    }
  }
  EXPECT_GE(replan_behind, 25);  // what the forecast is worth
  RecordProperty("replan_behind", replan_behind);
}

TEST(OracleDynamic, ReplanOnAStaticFieldIsTheBestRoute) {
  GenerationRequest r;
  r.counts = {8, 4, 2};
  r.seed = 4;
  const Scenario s = generate_scenario(r);
  EXPECT_EQ(fly(s, "replan").actions, fly(s, "best").actions);
}

TEST(OracleDynamic, FleeingPoIsAreFlownSafelyButNotExactly) {
  Rng rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    Scenario s = random_dynamic_field(trial, rng);
    s.dynamics->flee = true;
    const Flown oracle = fly(s, "best");
    EXPECT_FALSE(oracle.exact);
    EXPECT_EQ(oracle.metrics.collisions, 0) << s.name;
  }
}

TEST(OracleDynamic, OffRouteItStillFliesHomeSafely) {
  Rng rng(11);
  int knocked = 0;
  for (int trial = 0; trial < 30; ++trial) {
    const Scenario s = random_dynamic_field(trial, rng);
    const auto field = std::make_shared<const Field>(s);
    OraclePlanner oracle(field, testing::values_of("oracle", "best"), 1);
    oracle.train({}, {}, {});
    EpisodeState state = start_episode(*field);
    // Knock it off the plan with a first move of our own that collides with nothing.
    for (Action a : {Action::South, Action::East})
      if (const int to = field->target(state.cell, a); a != oracle.route().front() && to >= 0 && !field->blocked(to)) {
        step(*field, state, a);
        ++knocked;
        break;
      }
    while (!state.done()) step(*field, state, oracle.act(Present(*field, state)));
    EXPECT_EQ(state.end, EpisodeEnd::Landed) << s.name;
    EXPECT_EQ(state.collisions, 0) << s.name;
  }
  EXPECT_GE(knocked, 20);
}

TEST(OracleDynamic, SaveLoadGivesTheSameFlight) {
  Rng rng(5);
  const Scenario s = random_dynamic_field(4, rng);
  const auto field = std::make_shared<const Field>(s);
  OraclePlanner oracle(field, testing::values_of("oracle", "replan"), 1);
  oracle.train({}, {}, {});
  OraclePlanner copy(field, testing::values_of("oracle", "replan"), 2);
  copy.load(oracle.save());
  EXPECT_EQ(greedy_actions(copy), greedy_actions(oracle));
  EXPECT_EQ(copy.exact(), oracle.exact());
}

}  // namespace
}  // namespace farlab
