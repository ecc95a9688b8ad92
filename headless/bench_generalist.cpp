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

void generalist_flight(benchmark::State& bench, const Preset* field_preset, Configuration row, const char* preset) {
  const auto field = std::make_shared<const Field>(generate_preset_scenario(*field_preset, row, 1));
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
  const auto add = [](const Preset& p, const Configuration& row, const char* preset) {
    benchmark::RegisterBenchmark(fmt::format("generalist_flight/{}-{}/{}", p.name, row.pois, preset).c_str(),
                                 generalist_flight, &p, row, preset)
        ->Unit(benchmark::kMillisecond);
  };
  for (const Preset& p : presets())
    for (const Configuration& row : p.configurations) add(p, row, "beam");
  for (const char* name : {"forest10", "forest12"})
    for (const char* preset : {"wide", "greedy"}) add(*find_preset(name), find_preset(name)->configurations.front(), preset);
}

}  // namespace farlab::headless
