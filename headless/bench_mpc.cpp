#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>

#include "headless/bench_mpc.h"
#include "planners/registry.h"
#include "sim/generation.h"
#include "sim/presets.h"

namespace farlab::headless {

namespace {

std::shared_ptr<const Field> forest12_fire() {
  const Preset& preset = *find_preset("forest12");
  Scenario scenario = generate_preset_scenario(preset, *find_configuration(preset, 32), 1);
  scenario.dynamics = Dynamics{.every = 5, .p_burn = 0.3, .wind_to = Wind::SE, .wind_speed = 5, .seed = 1};
  return std::make_shared<const Field>(scenario);
}

std::unique_ptr<Planner> make_mpc(const std::shared_ptr<const Field>& field) {
  PlannerRegistry registry;
  register_builtin_planners(registry);
  return registry.make("mpc", field, 1);
}

void mpc_decide_forest12(benchmark::State& bench) {
  const auto field = forest12_fire();
  const std::unique_ptr<Planner> mpc = make_mpc(field);
  const EpisodeState start = start_episode(*field);
  for (auto _ : bench) benchmark::DoNotOptimize(mpc->act(Present(*field, start)));
}

// A whole flight, decision by decision: the start is one present, the slowest decision of a
// flight is what the window must keep up with.
void mpc_flight_forest12(benchmark::State& bench) {
  const auto field = forest12_fire();
  const std::unique_ptr<Planner> mpc = make_mpc(field);
  double slowest = 0;
  int decisions = 0;
  for (auto _ : bench) {
    for (EpisodeState state = start_episode(*field); !state.done(); ++decisions) {
      const auto start = std::chrono::steady_clock::now();
      const Action action = mpc->act(Present(*field, state));
      slowest = std::max(slowest,
                         std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
      step(*field, state, action);
    }
  }
  bench.counters["slowest_decision_ms"] = slowest;
  bench.counters["decisions"] = benchmark::Counter(decisions, benchmark::Counter::kAvgIterations);
}

}  // namespace

void register_mpc_benchmarks() {
  benchmark::RegisterBenchmark("mpc_decide/forest12/pois:32", mpc_decide_forest12)->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("mpc_flight/forest12/pois:32", mpc_flight_forest12)->Unit(benchmark::kMillisecond);
}

}  // namespace farlab::headless
