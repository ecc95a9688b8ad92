#include "experiment/plan.h"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

#include "sim/number_text.h"
#include "sim/scenario_file.h"

namespace farlab::experiment {

std::vector<Configuration> ExperimentPlan::configurations(const Preset& preset) const {
  std::vector<Configuration> out;
  for (const Configuration& c : preset.configurations)
    if (pois.empty() || std::find(pois.begin(), pois.end(), c.pois) != pois.end()) out.push_back(c);
  return out;
}

std::vector<JobSpec> plan_jobs(const ExperimentPlan& plan) {
  std::vector<JobSpec> jobs;
  const std::vector<int> fleets = plan.fleets.empty() ? std::vector<int>{0} : plan.fleets;
  const auto add = [&](JobIdentity field, std::shared_ptr<const Scenario> scenario) {
    for (int fleet : fleets)
      for (std::uint64_t seed = plan.first_seed; seed <= plan.last_seed; ++seed)
        for (const PlannerChoice& p : plan.planners)
          for (bool fresh : {false, true}) {
            if (fresh ? !(plan.on_fresh_fires && p.has_fresh_fire) : !plan.on_one_fire && p.has_fresh_fire) continue;
            JobSpec job;
            job.id = field;
            job.id.seed = seed;
            job.id.planner = p.planner;
            job.id.planner_preset = p.preset;
            job.id.fresh_fire = fresh;
            job.id.shield = plan.shield;
            job.id.fleet = fleet;
            job.scenario = scenario;
            job.budget = plan.budgets.of(p.planner, p.preset);
            job.dynamics = plan.dynamics;
            job.unseen = plan.unseen;
            jobs.push_back(std::move(job));
          }
  };
  for (const Preset* preset : plan.presets)
    for (const Configuration& c : plan.configurations(*preset)) {
      JobIdentity field;
      field.preset = preset->name;
      field.configuration = c;
      add(field, nullptr);
    }
  for (const ScenarioChoice& s : plan.scenarios) {
    JobIdentity field;
    field.scenario_file = s.file;
    add(field, s.scenario);
  }
  return jobs;
}

std::vector<JobSpec> in_running_order(std::vector<JobSpec> jobs) {
  // Training time grows with the cells and the PoIs (the state space of Q-learning is cells
  // times visited sets); a rough size is enough to put the long jobs first.
  const auto size = [](const JobSpec& j) -> long {
    if (j.scenario) return static_cast<long>(j.scenario->width) * j.scenario->height * (1 + j.scenario->pois.size());
    const Preset* p = find_preset(j.id.preset);
    return static_cast<long>(p ? p->side * p->side : 0) * (1 + j.id.configuration.pois);
  };
  std::stable_sort(jobs.begin(), jobs.end(), [&](const JobSpec& a, const JobSpec& b) { return size(a) > size(b); });
  return jobs;
}

std::vector<PlannerChoice> choose_planners(const PlannerRegistry& registry, const std::vector<std::string>& planners,
                                           const std::vector<std::string>& preset_of) {
  const auto known = [&] {
    std::string names;
    for (const PlannerInfo& p : registry.all()) names += (names.empty() ? "" : ", ") + p.name;
    return names;
  };
  std::vector<std::string> names = planners;
  if (names.empty())
    for (const PlannerInfo& p : registry.all()) names.push_back(p.name);
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (!registry.find(names[i]))
      throw std::invalid_argument(fmt::format("--planners: unknown planner {} (known: {})", names[i], known()));
    if (std::find(names.begin(), names.begin() + static_cast<long>(i), names[i]) !=
        names.begin() + static_cast<long>(i))
      throw std::invalid_argument(fmt::format("--planners: {} is given twice", names[i]));
  }
  std::vector<PlannerChoice> chosen_presets;
  for (const std::string& text : preset_of) {
    const std::size_t eq = text.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
      throw std::invalid_argument(fmt::format("--preset-of {}: expected PLANNER=PRESET, e.g. qlearning=paper", text));
    PlannerChoice c{text.substr(0, eq), text.substr(eq + 1)};
    const PlannerInfo* info = registry.find(c.planner);
    if (!info)
      throw std::invalid_argument(
          fmt::format("--preset-of {}: unknown planner {} (known: {})", text, c.planner, known()));
    if (std::find(names.begin(), names.end(), c.planner) == names.end())
      throw std::invalid_argument(fmt::format("--preset-of {}: {} is not one of --planners", text, c.planner));
    if (std::none_of(info->presets.begin(), info->presets.end(),
                     [&](const PlannerPreset& p) { return p.name == c.preset; })) {
      std::string presets;
      for (const PlannerPreset& p : info->presets) presets += (presets.empty() ? "" : ", ") + p.name;
      throw std::invalid_argument(
          fmt::format("--preset-of {}: {} has no preset {} (presets: {})", text, c.planner, c.preset, presets));
    }
    if (std::find(chosen_presets.begin(), chosen_presets.end(), c) != chosen_presets.end())
      throw std::invalid_argument(fmt::format("--preset-of {}: given twice", text));
    chosen_presets.push_back(std::move(c));
  }
  // In --planners order; a planner's presets in --preset-of order.
  std::vector<PlannerChoice> out;
  for (const std::string& name : names) {
    bool any = false;
    for (const PlannerChoice& c : chosen_presets)
      if (c.planner == name) {
        out.push_back(c);
        any = true;
      }
    if (!any) out.push_back({name, registry.find(name)->presets.front().name});
  }
  for (PlannerChoice& c : out) c.has_fresh_fire = registry.at(c.planner).values(c.preset).has("fresh_fire");
  return out;
}

std::pair<std::uint64_t, std::uint64_t> parse_seeds(const std::string& text) {
  const auto number = [&](std::string_view s) {
    const auto v = read_number(s, IntegerRange<std::uint64_t>{});
    if (!v)
      throw std::invalid_argument(
          fmt::format("--seeds {}: expected a count N (seeds 1..N) or a range A-B, e.g. 50 or 51-100", text));
    return *v;
  };
  const std::size_t dash = text.find('-');
  const std::uint64_t first = dash == std::string::npos ? 1 : number(std::string_view(text).substr(0, dash));
  const std::uint64_t last =
      number(dash == std::string::npos ? std::string_view(text) : std::string_view(text).substr(dash + 1));
  if (last < first || last == 0) throw std::invalid_argument(fmt::format("--seeds {}: the range holds no seed", text));
  // Seeds past this would wrap the loop counter; no experiment comes near.
  if (last - first >= 1000000) throw std::invalid_argument(fmt::format("--seeds {}: more than a million seeds", text));
  return {first, last};
}

std::vector<ScenarioChoice> read_scenario_folder(const std::filesystem::path& folder) {
  namespace fs = std::filesystem;
  if (!fs::is_directory(folder))
    throw std::invalid_argument(fmt::format("--scenarios {}: not a folder", folder.string()));
  std::vector<fs::path> files;
  for (const fs::directory_entry& e : fs::directory_iterator(folder))
    if (e.path().extension() == ".json" && e.is_regular_file()) files.push_back(e.path());
  if (files.empty())
    throw std::invalid_argument(fmt::format("--scenarios {}: no .json scenario files", folder.string()));
  std::sort(files.begin(), files.end());
  std::vector<ScenarioChoice> out;
  for (const fs::path& f : files)
    out.push_back({f.filename().string(), std::make_shared<const Scenario>(read_scenario_file(f))});
  return out;
}

}  // namespace farlab::experiment
