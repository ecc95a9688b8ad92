#include "app/comparison.h"

namespace farlab::app {

RunResult measure_run(const Planner& planner, const TrainingRequest& request, int episodes, double train_seconds) {
  RunResult r;
  r.planner = request.planner;
  r.preset = request.preset;
  r.seed = request.seed;
  r.episodes = episodes;
  r.train_seconds = train_seconds;
  r.episode = greedy_flight(planner);
  r.summary = planner.summary();
  return r;
}

void Comparison::add(RunResult result) {
  if (const auto row = find(result.planner, result.preset))
    results_[*row] = std::move(result);
  else
    results_.push_back(std::move(result));
}

std::optional<std::size_t> Comparison::find(std::string_view planner, std::string_view preset) const {
  for (std::size_t i = 0; i < results_.size(); ++i)
    if (results_[i].planner == planner && results_[i].preset == preset) return i;
  return std::nullopt;
}

namespace {

double value(const Metrics& m, ComparedMetric metric) {
  switch (metric) {
    case ComparedMetric::Coverage: return m.coverage;
    case ComparedMetric::Safety: return m.safety;
    case ComparedMetric::Energy: return m.energy;
  }
  return 0;
}

}  // namespace

std::optional<std::size_t> Comparison::best(ComparedMetric metric) const {
  std::optional<std::size_t> best;
  for (std::size_t i = 0; i < results_.size(); ++i)
    if (!best || value(metrics_of(results_[i].episode), metric) > value(metrics_of(results_[*best].episode), metric)) best = i;
  return best;
}

std::optional<TrainingRequest> RunQueue::next() {
  if (queue_.empty()) return std::nullopt;
  TrainingRequest request = std::move(queue_.front());
  queue_.pop_front();
  return request;
}

}  // namespace farlab::app
