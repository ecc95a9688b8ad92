// The measurements of docs/planners.md on spreading fire, printed as its tables (measurements,
// not tests: they assert nothing and take minutes; run them by hand on a Release build):
//   build/tests/dynamic_learners_measure against-best [--fields N]
//       Q-learning tuned, tuned with fire_tick=false and the GA tuned, each against the best
//       flight that lands, on the Forest8 fields 1..N (default 20) with 16 PoIs.
//   build/tests/dynamic_learners_measure unseen-fires [--fields N] [--fires K]
//       Q-learning tuned trained on the field's own fire or on fresh fires (fire_pool 1000), flown
//       closed-loop on K realisations it never saw (default 50), on the fields 1..N (default 10).
#include <CLI/CLI.hpp>

#include <cstdint>
#include <cstdio>
#include <functional>
#include <memory>
#include <vector>

#include "planners/ga/ga_planner.h"
#include "planners/qlearning/qlearning_planner.h"
#include "sim/fire_realisation.h"
#include "tests/planners/builtin_values.h"
#include "tests/planners/dynamic_forest8.h"

namespace farlab {
namespace {

using testing::values_of;
using testing::with;

using MakePlanner = std::function<std::unique_ptr<Planner>(std::shared_ptr<const Field>, std::uint64_t)>;

void against_best_table(int fields) {
  struct Row {
    const char* name;
    MakePlanner make;
  };
  const Row rows[] = {
      {"qlearning tuned",
       [](std::shared_ptr<const Field> field, std::uint64_t seed) -> std::unique_ptr<Planner> {
         return std::make_unique<QLearningPlanner>(std::move(field), values_of("qlearning", "tuned"), seed);
       }},
      {"qlearning tuned, `fire_tick=false`",
       [](std::shared_ptr<const Field> field, std::uint64_t seed) -> std::unique_ptr<Planner> {
         return std::make_unique<QLearningPlanner>(
             std::move(field), with(values_of("qlearning", "tuned"), {{"fire_tick", "false"}}), seed);
       }},
      {"ga tuned",
       [](std::shared_ptr<const Field> field, std::uint64_t seed) -> std::unique_ptr<Planner> {
         return std::make_unique<GaPlanner>(std::move(field), values_of("ga", "tuned"), seed);
       }},
  };
  std::vector<testing::AgainstBest> sums;
  for (const Row& row : rows) {
    std::printf("%s\n", row.name);
    sums.push_back(testing::against_best(1, static_cast<std::uint64_t>(fields), row.make));
  }
  std::printf(
      "\n| planner | PoIs visited (any flight) | on flights that land | the best landing flight | fields landed |\n");
  std::printf("|---|---|---|---|---|\n");
  for (std::size_t i = 0; i < sums.size(); ++i)
    std::printf("| %s | %d | %d | %d | %d of %d |\n", rows[i].name, sums[i].visited, sums[i].landed, sums[i].best,
                sums[i].fields_landed, fields);
}

void unseen_fires_table(int fields, int fires) {
  std::printf("| trained on | coverage | PoIs lost | flights that land |\n|---|---|---|---|\n");
  struct Training {
    const char* fresh_fire;
    const char* name;
  };
  for (const Training& t :
       {Training{"false", "the field's own fire"}, Training{"true", "fresh fires (`fire_pool` 1000)"}}) {
    double coverage = 0, lost = 0, returned = 0;
    int flights = 0;
    for (std::uint64_t seed = 1; seed <= static_cast<std::uint64_t>(fields); ++seed) {
      const auto field = testing::forest8_fire(16, seed);
      QLearningPlanner q(
          field, with(values_of("qlearning", "tuned"), {{"fresh_fire", t.fresh_fire}, {"fire_pool", "1000"}}), seed);
      q.train({}, {}, {});
      for (std::uint64_t k = 1; k <= static_cast<std::uint64_t>(fires); ++k) {
        const Metrics m = greedy_episode(q, fire_realisation(*field, field->scenario().dynamics->seed + k)).metrics;
        coverage += m.coverage;
        lost += m.lost;
        returned += m.returned;
        ++flights;
      }
    }
    std::printf("| %s | %.3f | %.2f | %.1f %% |\n", t.name, coverage / flights, lost / flights,
                100 * returned / flights);
    std::fflush(stdout);
  }
}

}  // namespace
}  // namespace farlab

int main(int argc, char** argv) {
  CLI::App app("The measurements of docs/planners.md on spreading fire (Forest8, 16 PoIs)");
  app.require_subcommand(1);
  int best_fields = 20, unseen_fields = 10, fires = 50;
  CLI::App* best = app.add_subcommand("against-best", "Learners against the best flight that lands");
  best->add_option("--fields", best_fields, "Fields 1..N")->check(CLI::Range(1, 1000));
  best->callback([&] { farlab::against_best_table(best_fields); });
  CLI::App* unseen = app.add_subcommand("unseen-fires", "Trained on one fire or on fresh fires, flown on unseen ones");
  unseen->add_option("--fields", unseen_fields, "Fields 1..N")->check(CLI::Range(1, 1000));
  unseen->add_option("--fires", fires, "Unseen realisations per field")->check(CLI::Range(1, 100000));
  unseen->callback([&] { farlab::unseen_fires_table(unseen_fields, fires); });
  CLI11_PARSE(app, argc, argv);
  return 0;
}
