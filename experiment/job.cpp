#include "experiment/job.h"

#include <fmt/format.h>

#include <stdexcept>

#include "sim/file_error.h"
#include "sim/generation.h"
#include "sim/scenario_file.h"

namespace farlab::experiment {

std::string JobIdentity::key() const {
  const std::string field = preset.empty() ? scenario_file
                                           : fmt::format("{} {}-{}-{}", preset, configuration.pois, configuration.fires,
                                                         configuration.obstacles);
  return fmt::format("{} seed {} {} ({}){}{}{}", field, seed, planner, planner_preset,
                     fresh_fire ? " on fresh fires" : "", shield ? "" : " without shield",
                     fleet > 0 ? fmt::format(" fleet of {}", fleet) : "");
}

Scenario job_scenario(const JobSpec& job) {
  Scenario s;
  if (job.scenario) {
    s = *job.scenario;
  } else {
    const Preset* preset = find_preset(job.id.preset);
    if (!preset) throw std::invalid_argument(fmt::format("unknown scenario preset {}", job.id.preset));
    s = generate_preset_scenario(*preset, job.id.configuration, job.id.seed);
  }
  if (job.dynamics) {
    s.dynamics = job.dynamics;
    s.dynamics->seed = job.id.seed;
  }
  if (job.id.fleet > 0) s.fleet = job.id.fleet;
  return s;
}

nlohmann::ordered_json job_to_json(const JobSpec& job) {
  nlohmann::ordered_json j;
  const JobIdentity& id = job.id;
  if (job.scenario) {
    j["scenario_file"] = id.scenario_file;
    j["scenario"] = scenario_to_json(*job.scenario);
  } else {
    j["preset"] = id.preset;
    j["configuration"] = {
        {"pois", id.configuration.pois}, {"fires", id.configuration.fires}, {"obstacles", id.configuration.obstacles}};
  }
  j["seed"] = id.seed;
  j["planner"] = id.planner;
  j["planner_preset"] = id.planner_preset;
  j["budget"] = {{"episodes", job.budget.episodes}, {"seconds", job.budget.seconds}};
  j["fresh_fire"] = id.fresh_fire;
  j["shield"] = id.shield;
  if (id.fleet > 0) j["fleet"] = id.fleet;
  if (job.dynamics) j["dynamics"] = dynamics_to_json(*job.dynamics);
  j["unseen"] = job.unseen;
  return j;
}

JobSpec job_from_json(const nlohmann::json& j) {
  try {
    JobSpec job;
    JobIdentity& id = job.id;
    if (j.contains("scenario")) {
      id.scenario_file = j.at("scenario_file").get<std::string>();
      job.scenario = std::make_shared<const Scenario>(scenario_from_json(j.at("scenario"), id.scenario_file));
    } else {
      id.preset = j.at("preset").get<std::string>();
      const auto& c = j.at("configuration");
      id.configuration = {c.at("pois").get<int>(), c.at("fires").get<int>(), c.at("obstacles").get<int>()};
    }
    id.seed = j.at("seed").get<std::uint64_t>();
    id.planner = j.at("planner").get<std::string>();
    id.planner_preset = j.at("planner_preset").get<std::string>();
    job.budget = {j.at("budget").at("episodes").get<int>(), j.at("budget").at("seconds").get<double>()};
    id.fresh_fire = j.at("fresh_fire").get<bool>();
    id.shield = j.at("shield").get<bool>();
    id.fleet = j.value("fleet", 0);
    if (j.contains("dynamics")) job.dynamics = read_dynamics(JsonField(j.at("dynamics"), "job"));
    job.unseen = j.at("unseen").get<int>();
    return job;
  } catch (const FileError& e) {
    throw std::invalid_argument(fmt::format("not a job: {}", e.what()));
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(fmt::format("not a job: {}", e.what()));
  }
}

}  // namespace farlab::experiment
