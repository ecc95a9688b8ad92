#include <fmt/format.h>
#include <unistd.h>

#include <iostream>
#include <memory>

#include "headless/command.h"
#include "headless/field_text.h"
#include "sim/field_check.h"
#include "sim/generation.h"
#include "sim/random.h"
#include "sim/trajectory.h"

namespace farlab::headless {

namespace {

struct DemoOptions {
  int pois = 16;
  std::uint64_t seed = 1;
};

std::string rescue_text(const std::optional<double>& step) { return step ? fmt::format("{:.1f}", *step) : "-"; }

// Until the planners exist, the demo shows a generated Forest8 field and what a seeded
// random flight over it scores, so the numbers of a learner have something to beat.
int run_demo(const DemoOptions& o) {
  const Preset& forest8 = *find_preset("forest8");
  const auto row = find_configuration(forest8, o.pois);
  if (!row) throw UsageError(fmt::format("--pois {}: forest8 has configurations with 16, 8 or 4 PoIs", o.pois));
  const Field field(generate_preset_scenario(forest8, *row, o.seed));

  Rng rng(o.seed);
  std::vector<Action> actions;
  EpisodeState s = start_episode(field);
  while (!s.done()) {
    actions.push_back(static_cast<Action>(rng.below(kActionCount)));
    step(field, s, actions.back());
  }
  const Replay r = replay(field, actions);
  const bool color = isatty(STDOUT_FILENO) != 0;

  fmt::print("{}: {}x{}, {} PoIs ({} HR, {} MR, {} LR), {} fires, {} obstacles\n\n", field.scenario().name,
             field.width(), field.height(), field.poi_count(), field.count(Risk::High), field.count(Risk::Moderate),
             field.count(Risk::Low), field.scenario().fires.size(), field.scenario().obstacles.size());
  fmt::print("{}\n", field_text(field, r.cells, color));
  fmt::print("B base  F fire  # obstacle  H/M/L PoI at high/moderate/low risk  * flown by a random policy\n\n");
  const auto issues = check_field(field.scenario());
  fmt::print("field check: {}\n", issues.empty() ? "every PoI can be reached and brought home" : "");
  for (const FieldIssue& i : issues) fmt::print("  {}\n", i.message);
  const Metrics& m = r.metrics;
  fmt::print(
      "random policy (seed {}): CR {:.3f}  SR {:.3f}  EC {:.3f}  steps {}  collisions {}  returned {}  "
      "reward {:.4f}\n",
      o.seed, m.coverage, m.safety, m.energy, m.steps, m.collisions, m.returned ? "yes" : "no", m.reward);
  fmt::print("mean rescue step: HR {}  MR {}  LR {}\n\n", rescue_text(m.rescue_step[0]), rescue_text(m.rescue_step[1]),
             rescue_text(m.rescue_step[2]));
  fmt::print("next: farlab-headless generate --preset forest8 --pois 16 --seed 7 -o field.json\n");
  return 0;
}

}  // namespace

void add_demo_command(CLI::App& app, CommandRun& run) {
  auto o = std::make_shared<DemoOptions>();
  CLI::App* sub = app.add_subcommand("demo", "Show a generated Forest8 field and a random flight's metrics");
  sub->add_option("--pois", o->pois, "16, 8 or 4 (the Forest8 rows)");
  sub->add_option("--seed", o->seed, "random seed for the field and the flight");
  sub->callback([o, &run] { run = [o] { return run_demo(*o); }; });
}

}  // namespace farlab::headless
