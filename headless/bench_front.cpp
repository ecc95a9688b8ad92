#include <benchmark/benchmark.h>

#include "headless/bench_front.h"
#include "planners/front/exact_front.h"
#include "sim/generation.h"

namespace farlab::headless {

namespace {

// The whole front of a preset's 16-PoI row, seed 1: search, final filter and every point's flight.
void front_of(benchmark::State& bench, const char* preset, Configuration row) {
  const Field field(generate_preset_scenario(*find_preset(preset), row, 1));
  for (auto _ : bench) benchmark::DoNotOptimize(exact_front(field).points.size());
}

}  // namespace

void register_front_benchmarks() {
  benchmark::RegisterBenchmark("front/forest10/16-8-4", front_of, "forest10", Configuration{16, 8, 4})
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("front/forest12/16-8-0", front_of, "forest12", Configuration{16, 8, 0})
      ->Unit(benchmark::kMillisecond);
}

}  // namespace farlab::headless
