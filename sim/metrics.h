#pragma once

#include <array>
#include <optional>

#include "sim/episode.h"

namespace farlab {

// The sum of each reward component of Eq. 10 over an episode.
struct RewardParts {
  double end = 0, poi = 0, col = 0, pow = 0;

  // Adds a step's reward to the component it belongs to.
  void add(const StepResult& step) {
    switch (step.part) {
      case RewardPart::End: end += step.reward; break;
      case RewardPart::Poi: poi += step.reward; break;
      case RewardPart::Col: col += step.reward; break;
      case RewardPart::Pow: pow += step.reward; break;
    }
  }
  friend bool operator==(const RewardParts&, const RewardParts&) = default;
};

// The metrics of one episode (SPEC section 3).
struct Metrics {
  double coverage = 1;  // CR: visited PoIs / all PoIs
  double safety = 1;    // SR, Eq. 8
  double energy = 1;    // EC, Eq. 6: max(0, En_T) / CE
  int steps = 0;
  int collisions = 0;
  bool returned = false;
  double reward = 0;
  RewardParts reward_parts;
  // Mean step at which the visited PoIs of each risk class were reached; none if no such visit.
  std::array<std::optional<double>, kRiskCount> rescue_step{};
  // SPEC section 7: PoIs lost to the fire, and the visits per risk class (the class at the visit).
  int lost = 0;
  std::array<int, kRiskCount> visited{};

  friend bool operator==(const Metrics&, const Metrics&) = default;
};

// Adds up an episode's steps into its metrics.
class MetricsTracker {
 public:
  explicit MetricsTracker(const Field& field) : field_(&field) {}

  // Records a step, given the state after it.
  void record(const EpisodeState& after, const StepResult& result);
  Metrics metrics(const EpisodeState& state) const;

 private:
  const Field* field_;
  double reward_ = 0;
  RewardParts parts_;
  std::array<long, kRiskCount> rescue_step_sum_{};
  std::array<int, kRiskCount> rescue_count_{};  // visits per class
};

}  // namespace farlab
