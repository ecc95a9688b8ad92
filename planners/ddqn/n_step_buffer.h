#pragma once

#include <memory>
#include <vector>

#include "planners/ddqn/double_q_learner.h"

namespace farlab {

// Folds an episode's steps into n-step transitions (Sutton 1988; Rainbow, Hessel et al. 2018):
// from s_t, the reward R = r_t + gamma r_{t+1} + ... + gamma^(k-1) r_{t+k-1} and the state
// s_{t+k} whose Q-value the target adds at gamma^k, k = n, or fewer where the episode ends
// first. n = 1 is the one-step transition of Algorithm 2.
class NStepBuffer {
 public:
  NStepBuffer(int n, double gamma) : pending_(static_cast<std::size_t>(n)), gamma_(gamma) {}

  // Forgets the steps of an unfinished episode.
  void clear() { count_ = 0; }

  // Adds the step from `before` by `action`, rewarded `reward`, to `next` on `world`, and calls
  // emit(Transition) for each transition it completes: the oldest once n steps wait, every one
  // left when `terminal` ends the episode.
  template <class Emit>
  void push(const std::shared_ptr<const Field>& world, const EpisodeState& before, Action action, double reward,
            const EpisodeState& next, bool terminal, Emit&& emit) {
    const int n = static_cast<int>(pending_.size());
    pending_[static_cast<std::size_t>((head_ + count_) % n)] = {before, action, reward};
    ++count_;
    if (count_ == n && !terminal) emit_oldest(world, next, false, emit);
    if (terminal)
      while (count_ > 0) emit_oldest(world, next, true, emit);
  }

 private:
  struct Pending {
    EpisodeState state;
    Action action = Action::Land;
    double reward = 0;
  };

  template <class Emit>
  void emit_oldest(const std::shared_ptr<const Field>& world, const EpisodeState& next, bool terminal, Emit& emit) {
    const int n = static_cast<int>(pending_.size());
    double sum = 0, discount = 1;
    for (int k = 0; k < count_; ++k) {
      sum += discount * pending_[static_cast<std::size_t>((head_ + k) % n)].reward;
      discount *= gamma_;
    }
    const Pending& oldest = pending_[static_cast<std::size_t>(head_)];
    emit(Transition{world, oldest.state, next, oldest.action, static_cast<float>(sum), terminal,
                    static_cast<float>(discount)});
    head_ = (head_ + 1) % n;
    --count_;
  }

  std::vector<Pending> pending_;  // a ring of the steps not yet emitted
  double gamma_;
  int head_ = 0, count_ = 0;
};

}  // namespace farlab
