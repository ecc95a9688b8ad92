#include "headless/bench_fleet.h"

#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include <optional>

#include "sim/fleet.h"
#include "sim/generation.h"
#include "sim/random.h"

namespace farlab::headless {

namespace {

// Joint steps under a seeded uniformly random policy on Forest12's hardest row, as
// environment_steps flies a lone UAV; episodes restart from a copied start state.
void fleet_steps(benchmark::State& bench, int uavs, std::optional<Dynamics> dynamics) {
  const Preset& preset = *find_preset("forest12");
  Scenario scenario = generate_preset_scenario(preset, preset.configurations.front(), 1);
  scenario.dynamics = dynamics;
  scenario.fleet = uavs;
  const Field field(scenario);
  const FleetState start(field);
  FleetState state = start;
  Rng rng(42);
  std::int64_t uav_steps = 0;
  for (auto _ : bench) {
    std::uint64_t bits = rng.next();
    JointAction actions{};
    for (int u = 0; u < uavs; ++u) {
      actions[u] = static_cast<Action>(bits % 5);
      bits /= 5;
    }
    uav_steps += state.flying();
    const FleetStepResult r = step(field, state, actions);
    benchmark::DoNotOptimize(r.flew);
    if (state.done()) state = start;
  }
  bench.counters["uav_steps/s"] = benchmark::Counter(static_cast<double>(uav_steps), benchmark::Counter::kIsRate);
}

}  // namespace

void register_fleet_benchmarks() {
  for (const int uavs : {1, 3, 8})
    benchmark::RegisterBenchmark(fmt::format("fleet_steps/forest12/uavs:{}", uavs).c_str(), fleet_steps, uavs,
                                 std::nullopt);
  // SPEC section 7's defaults: a tick every 10 steps, p_burn 0.2, no wind.
  benchmark::RegisterBenchmark("fleet_steps/forest12/dynamic/uavs:3", fleet_steps, 3, Dynamics{});
}

}  // namespace farlab::headless
