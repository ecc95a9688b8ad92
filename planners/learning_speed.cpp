#include "planners/learning_speed.h"

#include <algorithm>
#include <chrono>
#include <stdexcept>
#include <vector>

namespace farlab {

bool rescues_all_and_lands(const Metrics& flight) { return flight.coverage == 1.0 && flight.returned; }

LearningSpeed train_until_all_rescued(Planner& planner, const TrainingBudget& budget, int every,
                                      const ProgressCallback& progress, std::stop_token stop) {
  if (every < 1) throw std::invalid_argument("train_until_all_rescued: every must be at least 1");
  using Clock = std::chrono::steady_clock;
  LearningSpeed out;
  double checking = 0;  // seconds spent flying checkpoints, inside the training call's clock
  std::stop_source reached;
  const std::stop_callback forward(stop, [&] { reached.request_stop(); });
  planner.train(
      budget,
      [&](const TrainingProgress& p) {
        if (progress) progress(p);
        if (out.reached) return;
        out.episodes = p.episode;
        out.seconds = p.seconds - checking;
        if (p.episode % every != 0 && p.episode != p.total_episodes) return;
        const auto start = Clock::now();
        const bool all = rescues_all_and_lands(greedy_episode(planner).metrics);
        checking += std::chrono::duration<double>(Clock::now() - start).count();
        ++out.checkpoints;
        if (all) {
          out.reached = true;
          reached.request_stop();
        }
      },
      reached.get_token());
  return out;
}

LearningSpeedSummary summarize(std::span<const LearningSpeed> runs) {
  LearningSpeedSummary out;
  out.runs = static_cast<int>(runs.size());
  std::vector<double> episodes, seconds;
  for (const LearningSpeed& r : runs)
    if (r.reached) {
      episodes.push_back(r.episodes);
      seconds.push_back(r.seconds);
    }
  out.reached = static_cast<int>(episodes.size());
  const auto spread = [](std::vector<double> v) {
    LearningSpeedSummary::Spread s;
    if (v.empty()) return s;
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    s.median = n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
    s.min = v.front();
    s.max = v.back();
    return s;
  };
  out.episodes = spread(std::move(episodes));
  out.seconds = spread(std::move(seconds));
  return out;
}

}  // namespace farlab
