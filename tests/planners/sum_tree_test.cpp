#include "planners/replay/sum_tree.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "planners/replay/prioritized_replay.h"
#include "sim/random.h"

namespace farlab {
namespace {

// Pearson's chi-square statistic of observed counts against expected probabilities.
double chi_square(const std::vector<long>& observed, const std::vector<double>& probability, long draws) {
  double chi = 0;
  for (std::size_t i = 0; i < observed.size(); ++i) {
    const double expected = probability[i] * static_cast<double>(draws);
    chi += (static_cast<double>(observed[i]) - expected) * (static_cast<double>(observed[i]) - expected) / expected;
  }
  return chi;
}

TEST(SumTree, SumsStayExactAfterManyUpdates) {
  SumTree tree(1000);  // not a power of two
  Rng rng(5);
  std::vector<double> leaves(1000, 0.0);
  for (int k = 0; k < 200000; ++k) {
    const int slot = static_cast<int>(rng.below(1000));
    leaves[slot] = rng.uniform() * std::pow(10.0, static_cast<double>(rng.below(7)) - 3.0);
    tree.set(slot, leaves[slot]);
  }
  // Every inner node is exactly the sum of its children: no drift, whatever the history.
  for (int node = 1; node < tree.first_leaf(); ++node)
    ASSERT_EQ(tree.node_sum(node), tree.node_sum(2 * node) + tree.node_sum(2 * node + 1)) << node;
  // A tree built afresh from the same priorities has the same total, bit for bit.
  SumTree fresh(1000);
  for (int i = 0; i < 1000; ++i) fresh.set(i, leaves[i]);
  EXPECT_EQ(tree.total(), fresh.total());
  long double exact = 0;
  for (double p : leaves) exact += p;
  EXPECT_NEAR(tree.total(), static_cast<double>(exact), 1e-12 * static_cast<double>(exact));
  EXPECT_EQ(tree.min(), *std::min_element(leaves.begin(), leaves.end()));
}

TEST(SumTree, FindNeverReturnsAnEmptySlot) {
  SumTree tree(7);
  for (int i = 0; i < 7; ++i) tree.set(i, i % 2 ? 0.0 : 0.1 * (i + 1));
  Rng rng(1);
  for (int k = 0; k < 10000; ++k) EXPECT_NE(tree.get(tree.find(rng.uniform() * tree.total())), 0.0);
  // Boundaries and beyond: clamped onto a non-empty slot.
  for (double v : {0.0, tree.total(), std::nextafter(tree.total(), 0.0), -1.0, tree.total() * 2, 0.1, 0.1 + 0.3})
    EXPECT_NE(tree.get(tree.find(v)), 0.0) << v;
  EXPECT_EQ(tree.find(0.0), 0);
  EXPECT_EQ(tree.find(tree.total()), 6);
  EXPECT_THROW(tree.set(7, 1.0), std::out_of_range);
  EXPECT_THROW(tree.set(0, -1.0), std::invalid_argument);
}

TEST(SumTree, FindingManyAtOnceFindsWhatFindingEachFinds) {
  SumTree tree(1000);
  Rng rng(3);
  for (int i = 0; i < 1000; ++i) tree.set(i, i % 3 ? rng.uniform() : 0.0);
  std::vector<double> values{-1.0, 0.0, tree.total(), 2 * tree.total()};
  for (int k = 0; k < 100; ++k) values.push_back(rng.uniform() * tree.total());
  std::vector<int> slots(values.size());
  std::vector<double> consumed = values;
  tree.find(consumed, slots);
  for (std::size_t i = 0; i < values.size(); ++i) EXPECT_EQ(slots[i], tree.find(values[i])) << values[i];
}

TEST(SumTree, SamplingFrequenciesMatchPriorities) {
  SumTree tree(10);
  std::vector<double> probability(10);
  for (int i = 0; i < 10; ++i) {
    tree.set(i, i + 1.0);
    probability[i] = (i + 1.0) / 55.0;
  }
  Rng rng(2024);
  const long draws = 200000;
  std::vector<long> count(10, 0);
  for (long k = 0; k < draws; ++k) ++count[tree.find(rng.uniform() * tree.total())];
  // 9 degrees of freedom: P(chi^2 > 27.88) = 0.001.
  EXPECT_LT(chi_square(count, probability, draws), 27.88);
}

TEST(PrioritizedReplay, StratifiedSamplesFollowEq17) {
  PrioritizedReplay replay(8, 0.6, 0.01);
  std::vector<double> probability(8);
  double total = 0;
  for (int i = 0; i < 8; ++i) {
    ASSERT_EQ(replay.add(), i);
    replay.update(i, 0.5 * i);  // p_i = (|delta_i| + 0.01)^0.6
    total += std::pow(0.5 * i + 0.01, 0.6);
  }
  for (int i = 0; i < 8; ++i) {
    probability[i] = std::pow(0.5 * i + 0.01, 0.6) / total;  // Eq. 17
    EXPECT_NEAR(replay.probability(i), probability[i], 1e-12);
  }
  Rng rng(99);
  std::vector<int> slots(32);
  std::vector<float> weights(32);
  std::vector<long> count(8, 0);
  const int rounds = 5000;
  for (int r = 0; r < rounds; ++r) {
    replay.sample(0.4, rng, slots, weights);
    for (int s : slots) ++count[s];
  }
  // 7 degrees of freedom: P(chi^2 > 24.32) = 0.001.
  EXPECT_LT(chi_square(count, probability, 32L * rounds), 24.32);
}

TEST(PrioritizedReplay, ImportanceWeightsAsSchaulEtAl) {
  PrioritizedReplay replay(5, 0.7, 0.001);
  const std::vector<double> td = {0.1, -2.0, 0.5, 0.0, 1.0};
  for (int i = 0; i < 5; ++i) replay.update(replay.add(), td[i]);
  std::vector<double> p(5);
  for (int i = 0; i < 5; ++i) p[i] = std::pow(std::abs(td[i]) + 0.001, 0.7);
  const double sum = std::accumulate(p.begin(), p.end(), 0.0);
  for (double beta : {0.0, 0.4, 1.0}) {
    // w_i = (N P(i))^-beta / max_j w_j, the maximum over the whole memory.
    double max_w = 0;
    for (int j = 0; j < 5; ++j) max_w = std::max(max_w, std::pow(5 * p[j] / sum, -beta));
    for (int i = 0; i < 5; ++i)
      EXPECT_NEAR(replay.weight(i, beta), std::pow(5 * p[i] / sum, -beta) / max_w, 1e-12) << i << " " << beta;
  }
  std::vector<int> slots(64);
  std::vector<float> weights(64);
  Rng rng(3);
  replay.sample(0.5, rng, slots, weights);
  for (int k = 0; k < 64; ++k) {
    EXPECT_FLOAT_EQ(weights[k], static_cast<float>(replay.weight(slots[k], 0.5)));
    EXPECT_LE(weights[k], 1.0f);
  }
}

TEST(PrioritizedReplay, NewTransitionsTakeTheLargestPriorityAndTheRingWraps) {
  PrioritizedReplay replay(3, 0.6, 0.01);
  EXPECT_EQ(replay.add(), 0);
  EXPECT_EQ(replay.priority(0), 1.0);  // nothing larger seen yet
  replay.update(0, 9.0);
  const double top = std::pow(9.01, 0.6);
  EXPECT_EQ(replay.add(), 1);
  EXPECT_EQ(replay.priority(1), top);
  replay.update(1, 0.0);
  EXPECT_EQ(replay.add(), 2);
  EXPECT_EQ(replay.priority(2), top);  // the largest so far, not the latest
  EXPECT_EQ(replay.add(), 0);          // full: the oldest slot is reused
  EXPECT_EQ(replay.size(), 3);
  replay.update(2, std::nan(""));  // a diverged network's error keeps the largest priority
  EXPECT_EQ(replay.priority(2), top);
}

}  // namespace
}  // namespace farlab
