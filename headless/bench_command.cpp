#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include <memory>
#include <optional>

#include "headless/bench_fleet.h"
#include "headless/bench_forecast.h"
#include "headless/bench_front.h"
#include "headless/bench_generalist.h"
#include "headless/bench_mpc.h"
#include "headless/bench_planners.h"
#include "headless/bench_qlearning.h"
#include "headless/bench_shield.h"
#include "headless/command.h"
#include "sim/episode.h"
#include "sim/generation.h"
#include "sim/random.h"

namespace farlab::headless {

namespace {

// Raw environment steps per second under a seeded uniformly random policy, on the hardest
// row of a preset, static or with spreading fire; episodes restart from a copied start state,
// as rollouts do.
void environment_steps(benchmark::State& bench, const Preset* preset, std::optional<Dynamics> dynamics) {
  Scenario scenario = generate_preset_scenario(*preset, preset->configurations.front(), 1);
  scenario.dynamics = dynamics;
  const Field field(scenario);
  const EpisodeState start = start_episode(field);
  EpisodeState state = start;
  Rng rng(42);
  std::uint64_t bits = 0;
  int left = 0;
  std::int64_t episodes = 0;
  for (auto _ : bench) {
    // One 64-bit draw gives 27 actions: 5^27 < 2^64, taken digit by digit in base 5.
    if (left == 0) {
      bits = rng.next();
      left = 27;
    }
    const auto action = static_cast<Action>(bits % 5);
    bits /= 5;
    --left;
    const StepResult r = step(field, state, action);
    benchmark::DoNotOptimize(r.reward);
    if (r.done()) {
      state = start;
      ++episodes;
    }
  }
  bench.counters["steps/s"] = benchmark::Counter(static_cast<double>(bench.iterations()), benchmark::Counter::kIsRate);
  bench.counters["episodes"] = static_cast<double>(episodes);
}

void register_benchmarks() {
  for (const Preset& p : presets())
    benchmark::RegisterBenchmark(fmt::format("environment_steps/{}", p.name).c_str(), environment_steps, &p,
                                 std::nullopt);
  // SPEC section 7's defaults: a tick every 10 steps, p_burn 0.2, no wind.
  benchmark::RegisterBenchmark("environment_steps/forest12/dynamic", environment_steps, find_preset("forest12"),
                               Dynamics{});
  register_qlearning_and_oracle_benchmarks();
  register_ddqn_a2c_ga_benchmarks();
  register_forecast_benchmarks();
  register_mpc_benchmarks();
  register_shield_benchmarks();
  register_front_benchmarks();
  register_fleet_benchmarks();
  register_generalist_benchmarks();
}

int run_bench(std::vector<std::string> args) {
  register_benchmarks();
  std::vector<char*> argv;
  std::string program = "farlab-headless bench";
  argv.push_back(program.data());
  for (std::string& a : args) argv.push_back(a.data());
  int argc = static_cast<int>(argv.size());
  benchmark::Initialize(&argc, argv.data());
  if (benchmark::ReportUnrecognizedArguments(argc, argv.data())) return 2;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

}  // namespace

void add_bench_command(CLI::App& app, CommandRun& run) {
  CLI::App* sub = app.add_subcommand(
      "bench", "Run the benchmarks (Google Benchmark; its flags such as --benchmark_filter=REGEX pass through)");
  sub->allow_extras();
  sub->prefix_command();
  sub->callback([sub, &run] { run = [args = sub->remaining()] { return run_bench(args); }; });
}

}  // namespace farlab::headless
