#include "experiment/experiment.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <exception>
#include <map>
#include <memory>
#include <stdexcept>
#include <thread>

#include "experiment/manifest.h"
#include "experiment/plan.h"
#include "experiment/process_group.h"
#include "experiment/results_log.h"
#include "experiment/run_job.h"
#include "sim/atomic_write.h"
#include "sim/json_writer.h"
#include "sim/scenario_file.h"

namespace farlab::experiment {

namespace {

namespace fs = std::filesystem;

std::string list(const std::vector<int>& values) {
  std::string out;
  for (int v : values) out += fmt::format("{}{}", out.empty() ? "" : ", ", v);
  return out;
}

ExperimentPlan make_plan(const ExperimentOptions& o, const PlannerRegistry& registry) {
  ExperimentPlan plan;
  if (!o.table4 && o.presets.empty() && o.scenarios.empty())
    throw std::invalid_argument("give --table4 (the paper's grid), --presets NAMES or --scenarios DIR");
  if (!o.presets.empty()) {
    for (const std::string& name : o.presets) {
      const Preset* p = find_preset(name);
      if (!p)
        throw std::invalid_argument(fmt::format("--presets: unknown preset {} (forest8, forest10, forest12)", name));
      if (std::find(plan.presets.begin(), plan.presets.end(), p) != plan.presets.end())
        throw std::invalid_argument(fmt::format("--presets: {} is given twice", name));
      plan.presets.push_back(p);
    }
  } else if (o.table4) {
    for (const Preset& p : presets()) plan.presets.push_back(&p);
  }
  if (!o.pois.empty() && plan.presets.empty()) throw std::invalid_argument("--pois narrows --table4 or --presets");
  plan.pois = o.pois;
  for (int pois : o.pois) {
    const bool found = std::any_of(plan.presets.begin(), plan.presets.end(),
                                   [&](const Preset* p) { return find_configuration(*p, pois).has_value(); });
    if (!found) {
      std::string rows;
      for (const Preset* p : plan.presets) {
        std::vector<int> counts;
        for (const Configuration& c : p->configurations) counts.push_back(c.pois);
        rows += fmt::format("{}{} has {}", rows.empty() ? "" : "; ", p->name, list(counts));
      }
      throw std::invalid_argument(
          fmt::format("--pois {}: no configuration of the presets has that many ({})", pois, rows));
    }
  }
  if (!o.scenarios.empty()) plan.scenarios = read_scenario_folder(o.scenarios);
  plan.planners = choose_planners(registry, o.planners, o.preset_of);
  for (const std::string& b : o.budgets) plan.budgets.add(b);
  for (const std::string& name : plan.budgets.names()) {
    const std::size_t colon = name.find(':');
    const std::string planner = name.substr(0, colon);
    const bool used = std::any_of(plan.planners.begin(), plan.planners.end(), [&](const PlannerChoice& c) {
      return c.planner == planner && (colon == std::string::npos || c.preset == name.substr(colon + 1));
    });
    if (!used) throw std::invalid_argument(fmt::format("--budget {}=...: the experiment runs no {}", name, name));
  }
  std::tie(plan.first_seed, plan.last_seed) = parse_seeds(o.seeds);
  plan.dynamics = o.dynamics;
  const std::string fires = o.fires.value_or(o.dynamics ? "fresh" : "one");
  if (fires != "one" && fires != "fresh" && fires != "both")
    throw std::invalid_argument(fmt::format("--fires {}: expected one, fresh or both", fires));
  if (fires != "one" && !o.dynamics)
    throw std::invalid_argument(fmt::format("--fires {}: the fields' fire does not spread; add --dynamic", fires));
  plan.on_one_fire = fires != "fresh";
  plan.on_fresh_fires = fires != "one";
  const int unseen = o.unseen.value_or(o.dynamics ? kDefaultUnseen : 0);
  if (unseen < 0) throw std::invalid_argument(fmt::format("--unseen {}: must be 0 or more", unseen));
  if (unseen > 0 && !o.dynamics)
    throw std::invalid_argument(fmt::format("--unseen {}: the fields' fire does not spread; add --dynamic", unseen));
  plan.unseen = unseen;
  plan.shield = o.shield;
  for (std::size_t i = 0; i < o.fleets.size(); ++i) {
    const int k = o.fleets[i];
    if (k < 1 || k > kMaxFleet)
      throw std::invalid_argument(fmt::format("--fleet {}: a fleet has 1 to {} UAVs", k, kMaxFleet));
    if (std::find(o.fleets.begin(), o.fleets.begin() + static_cast<long>(i), k) !=
        o.fleets.begin() + static_cast<long>(i))
      throw std::invalid_argument(fmt::format("--fleet {}: given twice", k));
  }
  plan.fleets = o.fleets;
  return plan;
}

// "static" or the dynamics as the flags would give them, for a message.
std::string describe_fire(const std::optional<Dynamics>& d) {
  if (!d) return "a static";
  return fmt::format("a spreading (every {}, p_burn {}, wind to {} at {} m/s{})", d->every, d->p_burn,
                     wind_name(d->wind_to), d->wind_speed, d->flee ? ", flee" : "");
}

fs::path prepare_folder(const ExperimentOptions& o) {
  if (o.out.empty()) throw std::invalid_argument("give --out DIR, the experiment's folder");
  const fs::path out = o.out;
  // Missing folders are made, as `mkdir -p` would; the nearest one that exists must be a folder.
  fs::path existing = out;
  while (!existing.empty() && !fs::exists(existing)) existing = existing.parent_path();
  if (!existing.empty() && !fs::is_directory(existing))
    throw std::invalid_argument(fmt::format("--out {}: {} is not a folder", o.out, existing.string()));
  const fs::path results = out / "results.jsonl";
  std::error_code ec;
  if (!o.resume && fs::exists(results) && fs::file_size(results, ec) > 0)
    throw std::invalid_argument(fmt::format(
        "--out {}: results.jsonl already holds results; add --resume to continue it, or choose another folder", o.out));
  fs::create_directories(out);
  return out;
}

// Rank 0's side of a run, from the plan to an open results.jsonl.
struct Prepared {
  ExperimentPlan plan;
  std::size_t planned = 0;
  std::size_t already_done = 0;
  std::vector<JobSpec> pending;  // in running order
  fs::path folder;
  std::unique_ptr<ResultsAppender> appender;
  ManifestFacts manifest;
  nlohmann::ordered_json previous_manifest;
};

std::unique_ptr<Prepared> prepare(const ExperimentOptions& o, const PlannerRegistry& registry,
                                  const ExperimentHooks& hooks) {
  auto p = std::make_unique<Prepared>();
  p->plan = make_plan(o, registry);
  std::vector<JobSpec> jobs = plan_jobs(p->plan);
  p->planned = jobs.size();
  p->folder = prepare_folder(o);
  const fs::path results = p->folder / "results.jsonl";
  // The lock comes first: only then is no one else appending while the end is checked and cut.
  p->appender = std::make_unique<ResultsAppender>(results);
  const ResultsLog log = read_results_log(results);
  for (const std::string& w : log.warnings)
    if (hooks.warn) hooks.warn(w);
  if (log.damaged_end) p->appender->truncate(log.good_bytes);

  std::map<std::string, const ResultRecord*> done;
  for (const ResultRecord& r : log.records) done.emplace(r.id.key(), &r);
  for (const ResultRecord& r : log.records)
    if (r.program != o.program && hooks.warn) {
      hooks.warn(fmt::format("{} holds lines written by {}; this is {}", results.string(), r.program, o.program));
      break;
    }
  std::vector<JobSpec> pending;
  for (JobSpec& job : jobs) {
    const auto it = done.find(job.id.key());
    if (it == done.end()) {
      pending.push_back(std::move(job));
      continue;
    }
    const TrainingBudget& before = it->second->budget;
    if (before.episodes != job.budget.episodes || before.seconds != job.budget.seconds)
      throw std::invalid_argument(fmt::format(
          "--resume: {} ran {} with a budget of {}, this run asks for {}; give the same --budget, or another --out",
          results.string(), job.id.key(), describe_budget(before), describe_budget(job.budget)));
    const auto same_fire = [](const std::optional<Dynamics>& a, const std::optional<Dynamics>& b) {
      if (!a || !b) return a.has_value() == b.has_value();
      Dynamics x = *a, y = *b;
      x.seed = y.seed = 0;  // each job's own
      return x == y;
    };
    if (!same_fire(it->second->dynamics, job.dynamics))
      throw std::invalid_argument(fmt::format(
          "--resume: {} ran {} with {} fire, this run asks for {}; give the same fire flags, or another --out",
          results.string(), job.id.key(), describe_fire(it->second->dynamics), describe_fire(job.dynamics)));
    if (unseen_count(*it->second) != job.unseen)
      throw std::invalid_argument(
          fmt::format("--resume: {} ran {} with another --unseen; give the same, or another --out", results.string(),
                      job.id.key()));
    ++p->already_done;
  }
  p->pending = in_running_order(std::move(pending));

  // Every parameter of every planner preset, as the first field of the plan sets them up.
  ManifestFacts& m = p->manifest;
  m.program = o.program;
  m.plan = &p->plan;
  m.scenarios_folder = o.scenarios;
  m.jobs_planned = p->planned;
  m.jobs_before = p->already_done;
  const JobSpec first = plan_jobs(p->plan).front();
  m.environment = scenario_to_json(job_scenario(first))["params"];
  for (const PlannerChoice& c : p->plan.planners)
    m.planners.push_back(
        {c, p->plan.budgets.of(c.planner, c.preset), job_values(registry, c.planner, c.preset).to_json()});
  p->previous_manifest = read_previous_manifest(p->folder / "manifest.json");
  return p;
}

void write_manifest(const Prepared& p) {
  write_file_atomically(p.folder / "manifest.json", to_file_text(experiment_manifest(p.manifest, p.previous_manifest)));
}

}  // namespace

ExperimentOutcome run_experiment(const ExperimentOptions& o, const PlannerRegistry& registry,
                                 const ExperimentHooks& hooks) {
  const auto start = std::chrono::steady_clock::now();
  const auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  if (o.jobs < 0) throw std::invalid_argument(fmt::format("--jobs {}: must be 1 or more (0: every core)", o.jobs));
  const int threads = o.jobs > 0 ? o.jobs : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  std::unique_ptr<ProcessGroup> group = join_process_group(threads);
  const int rank = group->rank();
  const std::string host = this_process(threads).host;
  FieldReferences references;
  const JobRunner runner = [&](const JobSpec& job, std::stop_token stop) -> std::optional<std::string> {
    auto record = run_job(job, registry, o.program, references, stop);
    if (!record) return std::nullopt;
    record->host = host;
    record->rank = rank;
    return result_line(*record);
  };

  ExperimentOutcome outcome;
  if (group->rank() != 0) {
    group->work(threads, runner, hooks.stop);
    outcome.worker = true;
    return outcome;
  }

  // Rank 0 serves the other ranks even when its own set-up fails, so that they end too.
  std::unique_ptr<Prepared> prepared;
  std::exception_ptr error;
  try {
    prepared = prepare(o, registry, hooks);
  } catch (...) {
    error = std::current_exception();
  }
  std::vector<JobSpec> pending = prepared ? prepared->pending : std::vector<JobSpec>{};
  const std::size_t total = pending.size();
  if (prepared) {
    prepared->manifest.session = {o.command_line, utc_now(), 0, 0, false, true, group->processes()};
    try {
      write_manifest(*prepared);
    } catch (...) {
      error = std::current_exception();
      pending.clear();
    }
  }
  JobQueue queue(
      std::move(pending),
      [&](const std::string& line, std::size_t done, std::size_t all) {
        prepared->appender->append(line);
        if (hooks.progress) hooks.progress(done, all);
      },
      hooks.stop);
  if (hooks.progress && prepared && !error) hooks.progress(0, total);
  {
    std::jthread local([&] { run_worker_threads(queue, threads, runner, hooks.stop); });
    group->serve(queue);
  }
  if (!error) {
    // The manifest first, while the other ranks wait in MPI_Finalize: mpirun gives the processes
    // of an interrupted job about a second before it kills them.
    Session& session = prepared->manifest.session;
    session.jobs_run = queue.done();
    session.interrupted = hooks.stop.stop_requested() && queue.done() < total;
    session.running = false;
    session.processes = group->processes();
    session.wall_seconds = elapsed();
    try {
      write_manifest(*prepared);
    } catch (...) {
      error = std::current_exception();
    }
  }
  group.reset();  // MPI_Finalize: the other ranks may leave while this one writes the report
  if (error) std::rethrow_exception(error);

  Prepared& p = *prepared;
  outcome.planned = p.planned;
  outcome.already_done = p.already_done;
  outcome.run = p.manifest.session.jobs_run;
  outcome.interrupted = p.manifest.session.interrupted;
  const std::optional<std::string> failure = queue.failure();
  if (p.already_done + outcome.run > 0) outcome.report = write_report(p.folder, registry, hooks.paint_figure);
  outcome.wall_seconds = elapsed();
  p.manifest.session.wall_seconds = outcome.wall_seconds;
  write_manifest(p);
  if (failure) throw std::runtime_error(*failure);
  return outcome;
}

}  // namespace farlab::experiment
