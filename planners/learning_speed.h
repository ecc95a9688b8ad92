#pragma once

#include <span>
#include <stop_token>

#include "planners/planner.h"

namespace farlab {

// CR 1 as a learning target: the flight visits every PoI and lands. A flight that rescues all and
// runs out of battery on the way home has CR 1 too, but no crew would fly it.
bool rescues_all_and_lands(const Metrics& flight);

// When, in one training run, a learner's policy first rescues every PoI and lands.
struct LearningSpeed {
  bool reached = false;  // a checkpoint's greedy flight rescued every PoI and landed
  int episodes = 0;      // that checkpoint's episode (a GA's generation); not reached: the episodes trained
  double seconds = 0;    // training seconds to then, the checkpoints' flights left out
  int checkpoints = 0;   // greedy flights flown
};

// Trains `planner` with one Planner::train call of `budget` and, after every `every`-th episode
// and the budget's last, flies its greedy episode (greedy_episode: act() through the way-home
// shield, no exploration), stopping training at the first that rescues every PoI and lands.
// The flights are flown from the progress callback, between episodes, so the training is the
// one an unchecked call of the same budget makes, schedules and random draws alike; they see the
// policy act() flies at that moment (a network planner's kept best, a GA's fittest flight, the
// Q-table), never what a planner does only once training ends (Q-learning's route polish), so
// the count measures learning, not search after it. An exploring training episode that happens
// to rescue all does not count. `progress` sees every episode; `stop` ends training early.
LearningSpeed train_until_all_rescued(Planner& planner, const TrainingBudget& budget, int every,
                                      const ProgressCallback& progress, std::stop_token stop);

// What the runs of one learner over many seeds say: how many reached CR 1, and the median, least
// and most of their episodes and seconds (of those that reached it; zeros when none did).
struct LearningSpeedSummary {
  int runs = 0;
  int reached = 0;
  struct Spread {
    double median = 0, min = 0, max = 0;
  };
  Spread episodes, seconds;
};
LearningSpeedSummary summarize(std::span<const LearningSpeed> runs);

}  // namespace farlab
