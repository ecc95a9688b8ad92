#include "experiment/run_job.h"

#include <chrono>
#include <memory>

#include "sim/trajectory.h"

namespace farlab::experiment {

PlannerValues job_values(const PlannerRegistry& registry, std::string_view planner, std::string_view preset) {
  PlannerValues values = registry.at(planner).values(preset);
  if (values.has("threads")) values.set("threads", ParameterValue(1));
  return values;
}

std::optional<ResultRecord> run_job(const JobSpec& job, const PlannerRegistry& registry, std::string_view program,
                                    std::stop_token stop) {
  const auto field = std::make_shared<const Field>(job_scenario(job));
  const std::unique_ptr<Planner> planner =
      registry.make(field, job_values(registry, job.id.planner, job.id.planner_preset), job.id.seed);

  const auto start = std::chrono::steady_clock::now();
  planner->train(job.budget, {}, stop);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (stop.stop_requested()) return std::nullopt;

  const Trajectory flown = make_trajectory(*field, std::string(planner->name()), greedy_episode(*planner));
  ResultRecord r;
  r.id = job.id;
  r.program = program;
  r.scenario = field->scenario().name;
  r.budget = job.budget;
  r.metrics = flown.metrics;
  r.episodes_trained = static_cast<long>(planner->records().size());
  r.train_seconds = seconds;
  r.summary = planner->summary();
  return r;
}

}  // namespace farlab::experiment
