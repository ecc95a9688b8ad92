#pragma once

#include <span>

#include "planners/replay/sum_tree.h"
#include "sim/random.h"

namespace farlab {

// Proportional prioritized experience replay (Schaul et al. 2016) over the slots of a ring
// buffer the caller keeps: which slot a new transition goes to, which slots to learn from and
// with what importance weight, and their priorities. alpha = 0 is uniform replay.
class PrioritizedReplay {
 public:
  // `priority_epsilon` keeps a transition with zero TD error drawable.
  PrioritizedReplay(int capacity, double alpha, double priority_epsilon);

  int capacity() const { return tree_.capacity(); }
  int size() const { return size_; }
  double alpha() const { return alpha_; }

  // The slot for a new transition (the oldest one once full), stored at the largest priority
  // seen so far so that every transition is learnt from at least once.
  int add();

  // Draws slots.size() slots with probability Pb(i) = p_i^alpha / sum_k p_k^alpha (Eq. 17), one
  // from each of as many equal slices of the total (stratified), and their importance-sampling
  // weights w_i = (N Pb(i))^-beta / max_j w_j, the maximum over the whole memory so that weights
  // only scale updates down. Precondition: size() > 0, weights.size() == slots.size().
  void sample(double beta, Rng& rng, std::span<int> slots, std::span<float> weights) const;

  // Eq. 16: the priority of a slot from its TD error, stored as (|delta| + epsilon)^alpha; a
  // non-finite error (a diverged network) leaves the slot at the largest priority so far.
  void update(int slot, double td_error);

  // The stored priority p_i^alpha of a slot, and the sampling probability Pb(i) of Eq. 17.
  double priority(int slot) const { return tree_.get(slot); }
  double probability(int slot) const { return tree_.get(slot) / tree_.total(); }
  // The importance weight of a slot for `beta`, as sample() gives it.
  double weight(int slot, double beta) const;

 private:
  SumTree tree_;
  double alpha_;
  double priority_epsilon_;
  double max_priority_ = 1.0;  // stored form, already raised to alpha
  int size_ = 0;
  int next_ = 0;
};

}  // namespace farlab
