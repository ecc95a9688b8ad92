#include <benchmark/benchmark.h>

#include "headless/bench_shield.h"
#include "planners/way_home.h"
#include "planners/way_home_shield.h"
#include "sim/generation.h"

namespace farlab::headless {

namespace {

// Forest8's densest row, a tick every 5 steps, p_burn 0.3, wind to SE at 5 m/s: from the start, a
// full battery, so the forecast reaches its farthest horizon.
Field forest8_fire() {
  const Preset& preset = *find_preset("forest8");
  Scenario scenario = generate_preset_scenario(preset, preset.configurations.front(), 1);
  scenario.dynamics = Dynamics{5, 0.3, Wind::SE, 5.0, 1, false};
  return Field(scenario);
}

// The first free move off the base: the policy's action of the benchmark.
Action first_move(const Field& field) {
  for (Action a : {Action::East, Action::South, Action::West, Action::North})
    if (const int to = field.target(field.base_index(), a); to >= 0 && !field.blocked(to)) return a;
  return Action::Land;
}

// A step whose action keeps its way home: the forecast and one action judged, stopping early.
void shield_step(benchmark::State& bench) {
  const Field field = forest8_fire();
  const EpisodeState start = start_episode(field);
  const Present present(field, start);
  const Action policy = first_move(field);
  const ShieldParams params;
  for (auto _ : bench) benchmark::DoNotOptimize(shield_action(present, policy, params, 7).action);
}

// A step the shield overrides, at its dearest: the forecast and all five actions counted in every member.
void shield_override_step(benchmark::State& bench) {
  const Field field = forest8_fire();
  const EpisodeState start = start_episode(field);
  const Present present(field, start);
  const ShieldParams params;
  for (auto _ : bench) {
    const Forecast forecast = forecast_fire(present, shield_forecast(present, params, 7));
    const WayHome home(present, forecast);
    int holds = 0;
    for (Action a : {Action::North, Action::East, Action::South, Action::West, Action::Land})
      holds += home.count(a).holds;
    benchmark::DoNotOptimize(holds);
  }
}

}  // namespace

void register_shield_benchmarks() {
  benchmark::RegisterBenchmark("shield/forest8/members:100", shield_step)->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("shield/forest8/members:100/override", shield_override_step)
      ->Unit(benchmark::kMicrosecond);
}

}  // namespace farlab::headless
