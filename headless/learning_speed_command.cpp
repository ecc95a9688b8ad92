#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <memory>
#include <optional>

#include "experiment/budget.h"
#include "experiment/plan.h"
#include "headless/command.h"
#include "headless/interrupt_flag.h"
#include "headless/numeric_flags.h"
#include "headless/output_path.h"
#include "headless/progress_bar.h"
#include "planners/learning_speed.h"
#include "planners/registry.h"
#include "sim/atomic_write.h"
#include "sim/field.h"
#include "sim/generation.h"
#include "sim/json_writer.h"
#include "sim/presets.h"

namespace farlab::headless {

namespace {

struct LearningSpeedOptions {
  std::vector<std::string> planners = {"qlearning", "ddqn", "a2c", "ga"};
  std::vector<std::string> preset_of;
  std::vector<std::string> budgets;
  std::string field_preset = "forest10";
  int pois = 16;
  std::uint64_t field_seed = 1;
  std::string seeds = "10";
  int every = 10;
  std::string out;
};

nlohmann::ordered_json spread_json(const LearningSpeedSummary::Spread& s) {
  return {{"median", s.median}, {"min", s.min}, {"max", s.max}};
}

int run_learning_speed(const LearningSpeedOptions& o) {
  check_output_path("--out", o.out);
  PlannerRegistry registry;
  register_builtin_planners(registry);
  const std::vector<experiment::PlannerChoice> learners =
      experiment::choose_planners(registry, o.planners, o.preset_of);
  experiment::BudgetTable budgets;
  for (const std::string& b : o.budgets) budgets.add(b);
  const auto [first_seed, last_seed] = experiment::parse_seeds(o.seeds);
  const Preset* preset = find_preset(o.field_preset);
  if (!preset)
    throw UsageError(fmt::format("--field {}: no such preset (forest8, forest10, forest12)", o.field_preset));
  const std::optional<Configuration> configuration = find_configuration(*preset, o.pois);
  if (!configuration)
    throw UsageError(fmt::format("--pois {}: {} has no configuration with {} PoIs", o.pois, preset->name, o.pois));
  for (const experiment::PlannerChoice& c : learners) {
    const PlannerValues values = registry.at(c.planner).values(c.preset);
    // A network planner without keep_best sets the policy act() flies only when training ends, so
    // a checkpoint between episodes would fly the untrained network.
    if (values.has("keep_best") && !std::get<bool>(values.value("keep_best")))
      throw UsageError(
          fmt::format("{} ({}): keep_best is off, so its policy is set only when training ends and "
                      "has no checkpoints to fly",
                      c.planner, c.preset));
  }
  const auto field = std::make_shared<const Field>(generate_preset_scenario(*preset, *configuration, o.field_seed));

  std::optional<InterruptFlag> interrupted(std::in_place);
  std::stop_source stop;
  const long total_runs = static_cast<long>(learners.size() * (last_seed - first_seed + 1));
  long runs_done = 0;
  ProgressBar bar("runs");
  nlohmann::ordered_json results = nlohmann::ordered_json::array();
  std::vector<std::pair<std::string, LearningSpeedSummary>> table;
  for (const experiment::PlannerChoice& c : learners) {
    const TrainingBudget budget = budgets.of(c.planner, c.preset);
    std::vector<LearningSpeed> runs;
    nlohmann::ordered_json per_seed = nlohmann::ordered_json::array();
    nlohmann::ordered_json parameters;
    int planned = 0;
    for (std::uint64_t seed = first_seed; seed <= last_seed && !stop.stop_requested(); ++seed) {
      const std::unique_ptr<Planner> planner = registry.make(c.planner, field, seed, c.preset);
      parameters = planner->values().to_json();
      const LearningSpeed r = train_until_all_rescued(
          *planner, budget, o.every,
          [&](const TrainingProgress& p) {
            if (interrupted->raised()) stop.request_stop();
            planned = p.total_episodes;
            bar.update(
                runs_done, total_runs,
                fmt::format("{} ({}) seed {}: episode {}/{}", c.planner, c.preset, seed, p.episode, p.total_episodes));
          },
          stop.get_token());
      if (stop.stop_requested()) break;
      ++runs_done;
      runs.push_back(r);
      per_seed.push_back({{"seed", seed},
                          {"reached", r.reached},
                          {"episodes", r.episodes},
                          {"seconds", r.seconds},
                          {"checkpoints", r.checkpoints}});
    }
    // Stopped: the runs done are kept, a learner cut short with the seeds it finished.
    if (stop.stop_requested() && runs.empty()) break;
    const LearningSpeedSummary s = summarize(runs);
    table.emplace_back(fmt::format("{} ({})", c.planner, c.preset), s);
    results.push_back({{"planner", c.planner},
                       {"preset", c.preset},
                       {"parameters", parameters},
                       {"budget", {{"episodes", planned}, {"seconds", budget.seconds}}},
                       {"seeds", {{"first", first_seed}, {"last", last_seed}}},
                       {"reached", s.reached},
                       {"runs", s.runs},
                       {"episodes", spread_json(s.episodes)},
                       {"seconds", spread_json(s.seconds)},
                       {"per_seed", per_seed}});
    if (stop.stop_requested()) break;
  }
  bar.finish();
  interrupted.reset();
  const bool stopped = stop.stop_requested();
  if (stopped && runs_done == 0) {
    fmt::print(stderr, "farlab-headless: interrupted before any run was done, nothing written\n");
    return 130;
  }

  nlohmann::ordered_json doc;
  doc["format"] = "farlab-learning-speed/1";
  doc["program"] = fmt::format("farlab-headless {}", FARLAB_VERSION);
  doc["target"] =
      "the greedy flight (greedy_episode, through the way-home shield) rescues every PoI and lands, flown after every "
      "`every`-th training episode (a GA's generation) and the budget's last, between episodes of one training call";
  doc["field"] = {{"preset", preset->name},        {"pois", configuration->pois},
                  {"fires", configuration->fires}, {"obstacles", configuration->obstacles},
                  {"seed", o.field_seed},          {"name", field->scenario().name}};
  doc["every"] = o.every;
  doc["seconds"] = "training seconds, the checkpoints' flights left out; they depend on the machine";
  doc["learners"] = results;
  if (stopped) doc["interrupted"] = fmt::format("{} of {} runs done", runs_done, total_runs);
  write_file_atomically(o.out, to_file_text(doc));
  if (stopped) {
    fmt::print(stderr, "farlab-headless: interrupted: {} of {} runs done, kept in {}\n", runs_done, total_runs, o.out);
    return 130;
  }

  fmt::print("{} ({} PoIs, seed {}), checkpoint every {} episodes, seeds {}-{}:\n", preset->name, configuration->pois,
             o.field_seed, o.every, first_seed, last_seed);
  fmt::print("{:<28} {:>8}  {:>26}  {:>26}\n", "learner", "reached", "episodes median [min, max]",
             "seconds median [min, max]");
  for (const auto& [name, s] : table)
    fmt::print("{:<28} {:>5}/{:<2}  {:>10.0f} [{:.0f}, {:.0f}]  {:>10.2f} [{:.2f}, {:.2f}]\n", name, s.reached, s.runs,
               s.episodes.median, s.episodes.min, s.episodes.max, s.seconds.median, s.seconds.min, s.seconds.max);
  fmt::print("wrote {}\n", o.out);
  return 0;
}

}  // namespace

void add_learning_speed_command(CLI::App& app, CommandRun& run) {
  auto o = std::make_shared<LearningSpeedOptions>();
  CLI::App* sub = app.add_subcommand(
      "learning-speed",
      "Measure how fast each learner learns a fixed field: the episodes and training seconds until its greedy "
      "flight first rescues every PoI and lands (CR 1), checked every --every episodes, over --seeds planner seeds; "
      "writes --out (JSON); Ctrl-C stops and keeps the runs done in it");
  sub->add_option("--planners", o->planners, "learners to measure (default qlearning,ddqn,a2c,ga)")->delimiter(',');
  sub->add_option("--preset-of", o->preset_of,
                  "PLANNER=PRESET: measure that preset instead of the default; repeat for several presets of one "
                  "planner (qlearning=tuned --preset-of qlearning=tuned-no-polish)")
      ->delimiter(',');
  sub->add_option("--budget", o->budgets,
                  "PLANNER=EPISODES (ga: generations) or PLANNER=SECONDSs, as experiment's: the most a run trains "
                  "before it counts as not reached (default: each preset's own)")
      ->delimiter(',');
  sub->add_option("--field", o->field_preset, "the field's Table IV preset (default forest10)");
  add_number_flag(*sub, "--pois", o->pois, "the preset's configuration with this many PoIs (default 16)", kPoiCounts);
  add_number_flag(*sub, "--field-seed", o->field_seed, "the field's seed, as `generate --seed` (default 1)", kSeeds);
  sub->add_option("--seeds", o->seeds, "N: planner seeds 1..N (default 10); A-B: seeds A..B");
  add_number_flag(*sub, "--every", o->every, "episodes (ga: generations) between checkpoints (default 10)",
                  IntegerRange<int>{1});
  sub->add_option("--out", o->out, "the JSON file to write")->required();
  sub->callback([o, &run] { run = [o] { return run_learning_speed(*o); }; });
}

}  // namespace farlab::headless
