#pragma once

#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>
#include <deque>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "app/flown_episode.h"
#include "app/training_session.h"
#include "planners/planner.h"
#include "sim/metrics.h"

namespace farlab::app {

// One trained planner's row of the window's Compare table.
struct RunResult {
  std::string planner, preset;
  std::uint64_t seed = 0;
  int episodes = 0;  // episodes trained
  double train_seconds = 0;
  FlownEpisode episode;    // the greedy flight, its metrics in metrics_of(episode)
  nlohmann::json summary;  // Planner::summary() (the oracle's "exact")
};

// The result of a trained planner: flies and records its greedy episode. Planner, preset and seed come from
// the request (TrainingSession::request() has the preset resolved).
RunResult measure_run(const Planner& planner, const TrainingRequest& request, int episodes, double train_seconds);

// The metrics a Compare column shows, each better when higher.
enum class ComparedMetric { Coverage, Safety, Energy };

// The results of one field, in the order they were added; a planner+preset run again replaces its row.
class Comparison {
 public:
  void add(RunResult result);
  void clear() { results_.clear(); }
  std::span<const RunResult> results() const { return results_; }
  // The row of a planner+preset, if it has one.
  std::optional<std::size_t> find(std::string_view planner, std::string_view preset) const;
  // The index of the best row for a column (the first of equals), for highlighting; none if empty.
  std::optional<std::size_t> best(ComparedMetric metric) const;

 private:
  std::vector<RunResult> results_;
};

// A queue of requests for "run every planner": the window starts the next when the session ends.
class RunQueue {
 public:
  void push(TrainingRequest request) { queue_.push_back(std::move(request)); }
  // The oldest request, taken off the queue; none when it is empty.
  std::optional<TrainingRequest> next();
  bool empty() const { return queue_.empty(); }
  std::size_t size() const { return queue_.size(); }
  void clear() { queue_.clear(); }

 private:
  std::deque<TrainingRequest> queue_;
};

}  // namespace farlab::app
