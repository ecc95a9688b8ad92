#include <benchmark/benchmark.h>

#include "headless/bench_mpc.h"
#include "planners/registry.h"
#include "sim/generation.h"
#include "sim/presets.h"

namespace farlab::headless {

namespace {

void mpc_decide_forest12(benchmark::State& bench) {
  const Preset& preset = *find_preset("forest12");
  Scenario scenario = generate_preset_scenario(preset, *find_configuration(preset, 32), 1);
  scenario.dynamics = Dynamics{.every = 5, .p_burn = 0.3, .wind_to = Wind::SE, .wind_speed = 5, .seed = 1};
  const auto field = std::make_shared<const Field>(scenario);
  PlannerRegistry registry;
  register_builtin_planners(registry);
  const std::unique_ptr<Planner> mpc = registry.make("mpc", field, 1);
  const EpisodeState start = start_episode(*field);
  for (auto _ : bench) benchmark::DoNotOptimize(mpc->act(Present(*field, start)));
}

}  // namespace

void register_mpc_benchmarks() {
  benchmark::RegisterBenchmark("mpc_decide/forest12/pois:32", mpc_decide_forest12)->Unit(benchmark::kMillisecond);
}

}  // namespace farlab::headless
