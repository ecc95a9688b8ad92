#include <benchmark/benchmark.h>

#include "headless/bench_forecast.h"
#include "sim/forecast.h"
#include "sim/generation.h"

namespace farlab::headless {

namespace {

// One forecast from the start of forest12's first row with SPEC section 7's default fire (a tick
// every 10 steps, p_burn 0.2, no wind), as a planner would ask for one every tick.
void forecast_forest12(benchmark::State& bench, bool flee) {
  const Preset& preset = *find_preset("forest12");
  Scenario scenario = generate_preset_scenario(preset, preset.configurations.front(), 1);
  scenario.dynamics = Dynamics{.seed = 1, .flee = flee};
  const Field field(scenario);
  const EpisodeState start = start_episode(field);
  const Present present(field, start);
  for (auto _ : bench) {
    const Forecast f = forecast_fire(present, {.members = 1000, .ticks = 30, .seed = 7});
    benchmark::DoNotOptimize(f.median_ignition(0));
  }
}

}  // namespace

void register_forecast_benchmarks() {
  benchmark::RegisterBenchmark("forecast/forest12/members:1000/ticks:30", forecast_forest12, false)
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("forecast/forest12/flee/members:1000/ticks:30", forecast_forest12, true)
      ->Unit(benchmark::kMillisecond);
}

}  // namespace farlab::headless
