#include "experiment/run_job.h"

#include <chrono>
#include <memory>

#include "experiment/unseen_flights.h"
#include "sim/trajectory.h"

namespace farlab::experiment {

PlannerValues job_values(const PlannerRegistry& registry, std::string_view planner, std::string_view preset) {
  PlannerValues values = registry.at(planner).values(preset);
  if (values.has("threads")) values.set("threads", ParameterValue(1));
  return values;
}

PlannerValues job_values(const PlannerRegistry& registry, const JobIdentity& job) {
  PlannerValues values = job_values(registry, job.planner, job.planner_preset);
  if (values.has("fresh_fire")) values.set("fresh_fire", ParameterValue(job.fresh_fire));
  if (!job.shield) values.set("shield", ParameterValue(false));
  return values;
}

namespace {

std::array<StartRiskOutcome, kRiskCount> start_risk(const Field& field, const EpisodeState& end) {
  std::array<StartRiskOutcome, kRiskCount> out{};
  for (int k = 0; k < field.poi_count(); ++k) {
    StartRiskOutcome& o = out[static_cast<int>(field.pois()[k].risk)];
    ++o.pois;
    if (end.visited.contains(k)) ++o.rescued;
    if (end.lost.contains(k)) ++o.lost;
  }
  return out;
}

// A dynamic field's columns of the record: the fire, each start class's PoIs, the shield's
// overrides, and the flights on unseen fires beside the ceiling there.
void add_dynamic(ResultRecord& r, const JobSpec& job, const Planner& planner, const EpisodeState& end, int overrides,
                 FieldReferences& references, const PlannerRegistry& registry) {
  const Field& field = planner.field();
  r.dynamics = field.scenario().dynamics;
  r.start_risk = start_risk(field, end);
  r.shield_overrides = overrides;
  if (job.unseen == 0) return;
  if (!is_ceiling(registry, job.id.planner, job.id.planner_preset))
    r.unseen = fly_unseen(planner, job.unseen, job.id.fleet > 0);
  r.ceiling = references.ceilings.of(job, field, registry);
}

}  // namespace

std::optional<ResultRecord> run_job(const JobSpec& job, const PlannerRegistry& registry, std::string_view program,
                                    FieldReferences& references, std::stop_token stop) {
  const auto field = std::make_shared<const Field>(job_scenario(job));
  const std::unique_ptr<Planner> planner = registry.make(field, job_values(registry, job.id), job.id.seed);

  const auto start = std::chrono::steady_clock::now();
  planner->train(job.budget, {}, stop);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (stop.stop_requested()) return std::nullopt;

  ResultRecord r;
  r.id = job.id;
  r.program = program;
  r.scenario = field->scenario().name;
  r.budget = job.budget;
  r.episodes_trained = static_cast<long>(planner->records().size());
  r.train_seconds = seconds;
  r.summary = planner->summary();
  if (job.id.fleet > 0) {
    // The field's best return and its front are a lone UAV's: a fleet's job flies beside neither.
    const FleetRecord flight = greedy_fleet_episode(*planner);
    r.metrics = flight.metrics.fleet;
    r.fleet = fleet_outcome(flight.metrics);
    if (field->dynamic())
      add_dynamic(r, job, *planner, flight.final_state().shared(), static_cast<int>(flight.shielded.size()), references,
                  registry);
    return r;
  }
  const EpisodeRecord episode = greedy_episode(*planner);
  r.metrics = make_trajectory(*field, std::string(planner->name()), episode).metrics;
  if (field->dynamic()) {
    add_dynamic(r, job, *planner, episode.final_state, static_cast<int>(episode.shielded.size()), references, registry);
  } else {
    if (job.id.planner == kCeilingPlanner && job.id.planner_preset == kBestReturnPreset)
      r.best_return = BestReturn{r.metrics.reward, r.metrics.energy, r.summary.value("exact", false)};  // its own
    else if (registry.find(kCeilingPlanner))
      r.best_return = references.best_returns.of(job, *field, registry);
    if (const auto front = references.fronts.of(job, *field)) r.front = front_place(*front, episode);
  }
  return r;
}

}  // namespace farlab::experiment
