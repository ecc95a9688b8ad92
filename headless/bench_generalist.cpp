#include "headless/bench_generalist.h"

#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include <memory>

#include "headless/bench_planners.h"
#include "planners/generalist/generalist_planner.h"
#include "sim/generation.h"
#include "sim/trajectory.h"

namespace farlab::headless {

namespace {

void generalist_flight(benchmark::State& bench, const char* preset) {
  const Preset& forest12 = *find_preset("forest12");
  const auto field =
      std::make_shared<const Field>(generate_preset_scenario(forest12, forest12.configurations.front(), 1));
  const PlannerValues values = builtin_values("generalist", preset);
  shipped_generalist_model();
  for (auto _ : bench) {
    const GeneralistPlanner planner(field, values, 1);
    benchmark::DoNotOptimize(greedy_episode(planner).metrics.coverage);
  }
  const GeneralistPlanner planner(field, values, 1);
  const Metrics flown = greedy_episode(planner).metrics;
  bench.counters["CR"] = flown.coverage;
  bench.counters["EC"] = flown.energy;
}

}  // namespace

void register_generalist_benchmarks() {
  for (const char* preset : {"beam", "greedy"})
    benchmark::RegisterBenchmark(fmt::format("generalist_flight/forest12-64/{}", preset).c_str(), generalist_flight,
                                 preset)
        ->Unit(benchmark::kMillisecond);
}

}  // namespace farlab::headless
