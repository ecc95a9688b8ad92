#include "experiment/manifest.h"

#include <ctime>
#include <fstream>

#include "experiment/budget.h"
#include "planners/machine_dependence.h"
#include "sim/scenario_file.h"

namespace farlab::experiment {

namespace {

using nlohmann::ordered_json;

ordered_json processes_json(const std::vector<ProcessInfo>& processes) {
  ordered_json out = ordered_json::array();
  for (std::size_t rank = 0; rank < processes.size(); ++rank) {
    const ProcessInfo& p = processes[rank];
    out.push_back({{"rank", rank}, {"host", p.host}, {"cores", p.cores}, {"threads", p.threads}});
  }
  return out;
}

ordered_json session_json(const Session& s) {
  return {{"command_line", s.command_line},
          {"started_at", s.started_at},
          {"wall_seconds", s.wall_seconds},
          {"jobs_run", s.jobs_run},
          {"interrupted", s.interrupted},
          {"running", s.running},
          {"processes", processes_json(s.processes)}};
}

}  // namespace

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

nlohmann::ordered_json read_previous_manifest(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) return nullptr;
  const ordered_json j = ordered_json::parse(in, nullptr, false);
  return j.is_object() ? j : ordered_json(nullptr);
}

ordered_json experiment_manifest(const ManifestFacts& f, const nlohmann::ordered_json& previous) {
  const ExperimentPlan& plan = *f.plan;
  ordered_json m;
  m["format"] = "farlab-experiment/1";
  m["program"] = f.program;
  m["command_line"] = f.session.command_line;
  m["started_at"] = f.session.started_at;
  m["wall_seconds"] = f.session.wall_seconds;
  m["running"] = f.session.running;
  m["interrupted"] = f.session.interrupted;

  ordered_json presets = ordered_json::array();
  for (const Preset* p : plan.presets) {
    ordered_json rows = ordered_json::array();
    for (const Configuration& c : plan.configurations(*p))
      rows.push_back({{"pois", c.pois}, {"fires", c.fires}, {"obstacles", c.obstacles}});
    presets.push_back({{"name", p->name}, {"width", p->side}, {"height", p->side}, {"configurations", rows}});
  }
  ordered_json files = ordered_json::array();
  for (const ScenarioChoice& s : plan.scenarios) files.push_back({{"file", s.file}, {"name", s.scenario->name}});
  m["fields"] = {{"presets", presets}, {"scenarios_folder", f.scenarios_folder}, {"scenario_files", files}};
  m["environment"] = f.environment;
  m["seeds"] = {{"first", plan.first_seed},
                {"last", plan.last_seed},
                {"rule",
                 "seed s draws the preset field as `farlab-headless generate --preset P --pois N --seed s`; the "
                 "planner is seeded with s too (scenario files: s is the planner's seed only)"}};
  if (plan.dynamics) {
    ordered_json fire = dynamics_to_json(*plan.dynamics);
    fire["seed"] = "the job's seed s";
    m["dynamics"] = std::move(fire);
    m["fires"] = plan.on_one_fire && plan.on_fresh_fires ? "both" : plan.on_fresh_fires ? "fresh" : "one";
    m["unseen"] = {
        {"count", plan.unseen},
        {"rule",
         "fire seeds s + 1 ... s + count, each greedy policy flown closed-loop (the oracle's best preset "
         "excepted: its flight there is the ceiling)"},
        {"ceiling",
         "on each of those realisations the oracle's best preset made on the realisation (it plans with it), seeded "
         "with s, planned and flown: once per field and seed in each process; every line holds it"}};
  }

  if (!plan.fleets.empty())
    m["fleets"] = {{"sizes", plan.fleets},
                   {"rule",
                    "each size a set of rows: every job flies its planner's greedy fleet episode (SPEC section 10) on "
                    "its field with that many UAVs; its unseen flights and ceiling too"}};

  ordered_json planners = ordered_json::array();
  for (const PlannerSetting& p : f.planners)
    planners.push_back({{"planner", p.choice.planner},
                        {"preset", p.choice.preset},
                        {"budget", {{"episodes", p.budget.episodes}, {"seconds", p.budget.seconds}}},
                        {"budget_text", describe_budget(p.budget)},
                        {"reproducibility", machine_dependence(p.budget, false)},
                        {"parameters", p.parameters}});
  m["planners"] = planners;
  m["jobs"] = {{"planned", f.jobs_planned},
               {"in_results_before", f.jobs_before},
               {"run", f.session.jobs_run},
               {"in_results", f.jobs_before + f.session.jobs_run}};

  const std::vector<ProcessInfo>& processes = f.session.processes;
  int threads = 0;
  for (const ProcessInfo& p : processes) threads += p.threads;
  m["machine"] = {{"hostname", processes.empty() ? "" : processes.front().host},
                  {"cores", processes.empty() ? 0 : processes.front().cores},
                  {"processes", processes.size()},
                  {"worker_threads", threads},
                  {"ranks", processes_json(processes)}};

  ordered_json sessions = ordered_json::array();
  if (previous.is_object())
    if (const auto it = previous.find("sessions"); it != previous.end() && it->is_array())
      for (ordered_json s : *it) {
        // A session still marked running when the next one starts was killed.
        if (s.is_object() && s.value("running", false)) {
          s["running"] = false;
          s["killed"] = true;
        }
        sessions.push_back(s);
      }
  sessions.push_back(session_json(f.session));
  m["sessions"] = sessions;
  return m;
}

}  // namespace farlab::experiment
