#include "planners/replay/prioritized_replay.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "sim/portable_math.h"

namespace farlab {

PrioritizedReplay::PrioritizedReplay(int capacity, double alpha, double priority_epsilon)
    : tree_(capacity), alpha_(alpha), priority_epsilon_(priority_epsilon) {
  if (!(alpha >= 0) || !(priority_epsilon > 0))
    throw std::invalid_argument("PrioritizedReplay: alpha must be >= 0 and epsilon > 0");
}

int PrioritizedReplay::add() {
  const int slot = next_;
  next_ = (next_ + 1) % capacity();
  size_ = std::min(size_ + 1, capacity());
  tree_.set(slot, max_priority_);
  return slot;
}

void PrioritizedReplay::update(int slot, double td_error) {
  // A diverged network's error (inf, NaN) keeps the slot at the largest priority instead.
  const double p =
      std::isfinite(td_error) ? portable::pow(std::abs(td_error) + priority_epsilon_, alpha_) : max_priority_;  // Eq. 16
  if (!std::isfinite(p)) return;
  tree_.set(slot, p);
  max_priority_ = std::max(max_priority_, p);
}

double PrioritizedReplay::weight(int slot, double beta) const {
  // w_i / max_j w_j = (N Pb(i))^-beta / (N Pb_min)^-beta = (p_min / p_i)^beta.
  return portable::pow(tree_.min() / tree_.get(slot), beta);
}

void PrioritizedReplay::sample(double beta, Rng& rng, std::span<int> slots, std::span<float> weights) const {
  const std::size_t count = slots.size();
  const double slice = tree_.total() / static_cast<double>(count);
  // A chunk of draws descends the tree together (SumTree::find of many); on the stack, so that
  // sampling allocates nothing.
  constexpr std::size_t kChunk = 64;
  std::array<double, kChunk> values;
  for (std::size_t begin = 0; begin < count; begin += kChunk) {
    const std::size_t n = std::min(kChunk, count - begin);
    for (std::size_t i = 0; i < n; ++i) values[i] = slice * (static_cast<double>(begin + i) + rng.uniform());  // Eq. 17
    tree_.find(std::span<double>(values.data(), n), slots.subspan(begin, n));
    for (std::size_t i = begin; i < begin + n; ++i) weights[i] = static_cast<float>(weight(slots[i], beta));
  }
}

}  // namespace farlab
