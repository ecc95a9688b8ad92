#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <variant>

#include "headless/command.h"
#include "headless/numeric_flags.h"
#include "sim/fire_realisation.h"
#include "sim/json_writer.h"
#include "sim/metrics_spread.h"
#include "sim/trajectory_file.h"

namespace farlab::headless {

namespace {

struct EvaluateOptions {
  std::string path;
  int realisations = 0;
};

// The same actions flown on `count` other realisations of the fire (seeds seed + 1 ..
// seed + count): the mean and std of CR, lost, SR and EC, how robust the plan is to the fire.
template <class T>
nlohmann::ordered_json realisations_json(const T& t, int count) {
  const Field field(t.scenario);
  const std::uint64_t seed = t.scenario.dynamics->seed;
  std::vector<Metrics> flights;
  for (int k = 1; k <= count; ++k)
    flights.push_back(
        flight_metrics(replay_trajectory(fire_realisation(field, seed + static_cast<std::uint64_t>(k)), t).metrics));
  const MetricsSpread spread = spread_of(flights);
  nlohmann::ordered_json j;
  j["count"] = count;
  j["seeds"] = nlohmann::ordered_json::array({seed + 1, seed + static_cast<std::uint64_t>(count)});
  for (const auto& [name, s] : {std::pair<const char*, const MeanStd*>{"coverage", &spread.coverage},
                                {"lost", &spread.lost},
                                {"safety", &spread.safety},
                                {"energy", &spread.energy}})
    j[name] = {{"mean", s->mean}, {"std", s->std}};
  return j;
}

// A lone UAV's trajectory or a fleet's: the same checks and the same output, the fleet's metrics
// with `landed` and `uavs`.
template <class T>
int evaluate(const EvaluateOptions& o, const T& t) {
  if (o.realisations > 0 && !t.scenario.dynamics)
    throw UsageError(
        fmt::format("--realisations {}: {} is flown on a static field (no dynamics)", o.realisations, o.path));
  const Field field(t.scenario);
  const auto r = replay_trajectory(field, t);
  const nlohmann::ordered_json metrics = metrics_to_json(r.metrics, true, field.dynamic());
  if (o.realisations > 0)
    std::cout << to_file_text({{"metrics", metrics}, {"realisations", realisations_json(t, o.realisations)}});
  else
    std::cout << to_file_text(metrics);
  const auto disagreements = trajectory_disagreements(t, r);
  for (const std::string& d : disagreements) fmt::print(stderr, "{}: {}\n", o.path, d);
  if (!disagreements.empty())
    fmt::print(stderr, "farlab-headless: {}: the file disagrees with the replay of its actions\n", o.path);
  return disagreements.empty() ? 0 : 1;
}

int run_evaluate(const EvaluateOptions& o) {
  return std::visit([&](const auto& t) { return evaluate(o, t); }, read_any_trajectory_file(o.path));
}

}  // namespace

void add_evaluate_command(CLI::App& app, CommandRun& run) {
  auto o = std::make_shared<EvaluateOptions>();
  CLI::App* sub = app.add_subcommand(
      "evaluate",
      "Replay a trajectory file's actions on its scenario and print the metrics as JSON; exit 1 when "
      "the file's cells or metrics disagree with the replay");
  sub->add_option("--trajectory", o->path, "trajectory file (farlab-trajectory/1, /2 or /3, a fleet's)")->required();
  add_number_flag(*sub, "--realisations", o->realisations,
                  "on a dynamic field, also fly the actions on N other fire seeds (seed+1 .. seed+N) and report "
                  "the mean and std of coverage, lost, safety and energy",
                  IntegerRange<int>{1, 100000});
  sub->callback([o, &run] { run = [o] { return run_evaluate(*o); }; });
}

}  // namespace farlab::headless
