#include <gtest/gtest.h>

#include <algorithm>

#include "sim/fire_realisation.h"
#include "sim/generation.h"
#include "tests/planners/builtin_values.h"

namespace farlab {
namespace {

// SPEC section 11's test of a planner without foresight: flown on two realisations of one
// field, it takes the same actions up to the first step whose present differs.

// A spreading fire from one source, slow enough that two realisations often agree for a while.
Scenario slow_fire_field(std::uint64_t seed) {
  GenerationRequest r;
  r.width = r.height = 7;
  r.counts = {5, 1, 2};
  r.seed = seed;
  Scenario s = generate_scenario(r);
  s.dynamics = Dynamics{.every = 3, .p_burn = 0.15, .wind_to = Wind::SE, .wind_speed = 2, .seed = seed};
  return s;
}

std::vector<int> burning_now(const Field& world, const EpisodeState& state) {
  const std::span<const int> cells = world.fire().burning_cells(state.tick);
  std::vector<int> sorted(cells.begin(), cells.end());
  std::sort(sorted.begin(), sorted.end());
  return sorted;
}

// The first tick at which two realisations burn differently (their last tick + 1 if never).
int first_different_tick(const Field& a, const Field& b) {
  const int last = std::max(a.fire().last_tick(), b.fire().last_tick());
  for (int t = 0; t <= last; ++t) {
    EpisodeState at;
    at.tick = t;
    if (burning_now(a, at) != burning_now(b, at)) return t;
  }
  return last + 1;
}

// A realisation of `field` that agrees with `base` for at least `ticks` ticks and then differs.
Field realisation_agreeing_for(const Field& field, const Field& base, int ticks) {
  for (std::uint64_t seed = 1000;; ++seed) {
    Field other = fire_realisation(field, seed);
    const int differs = first_different_tick(base, other);
    if (differs > ticks && differs <= base.fire().last_tick()) return other;
  }
}

// Flies the planner on both realisations and checks that it takes the same action at every
// step whose present is the same.
void expect_same_actions_while_presents_agree(const Planner& planner, const Field& a, const Field& b) {
  const EpisodeRecord fa = greedy_episode(planner, a), fb = greedy_episode(planner, b);
  const int both = std::min(fa.steps(), fb.steps());
  int compared = 0;
  for (; compared < both; ++compared) {
    const EpisodeState &sa = fa.states[compared], &sb = fb.states[compared];
    if (!(sa == sb) || burning_now(a, sa) != burning_now(b, sb)) break;
    EXPECT_EQ(fa.actions[compared], fb.actions[compared])
        << planner.name() << " " << planner.preset() << ": step " << compared;
  }
  // The fires agree for two ticks, and tick 3 comes after step 3 * every: until then only the
  // planner could make the presents differ.
  EXPECT_GE(compared, std::min(both, 3 * a.tick_every())) << planner.name() << " " << planner.preset();
}

int budget(std::string_view planner) {
  if (planner == "qlearning") return 1000;
  if (planner == "ga") return 10;
  return 30;
}

TEST(PresentOnly, EveryPlannerWithoutForesightActsTheSameUntilThePresentDiffers) {
  const PlannerRegistry& registry = testing::builtin_registry();
  for (const PlannerInfo& info : registry.all())
    for (const PlannerPreset& preset : info.presets) {
      for (std::uint64_t seed = 1; seed <= 2; ++seed) {
        const auto field = std::make_shared<const Field>(slow_fire_field(seed));
        const auto planner = registry.make(field, info.values(preset.name), seed);
        if (planner->clairvoyant()) continue;
        planner->train({budget(info.name), 0}, {}, {});
        // Neither realisation is the one it trained on.
        const Field a = fire_realisation(*field, seed + 1);
        const Field b = realisation_agreeing_for(*field, a, 2);
        expect_same_actions_while_presents_agree(*planner, a, b);
      }
    }
}

TEST(PresentOnly, OnlyTheOraclesForecastPresetsAreClairvoyant) {
  const PlannerRegistry& registry = testing::builtin_registry();
  const auto field = std::make_shared<const Field>(slow_fire_field(1));
  for (const PlannerInfo& info : registry.all())
    for (const PlannerPreset& preset : info.presets) {
      const PlannerValues values = info.values(preset.name);
      const bool forecast = info.name == "oracle" && std::get<bool>(values.value("forecast"));
      EXPECT_EQ(registry.make(field, values, 1)->clairvoyant(), forecast) << info.name << " " << preset.name;
    }
}

}  // namespace
}  // namespace farlab
