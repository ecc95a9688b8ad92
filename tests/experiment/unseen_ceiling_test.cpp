#include <fmt/format.h>
#include <gtest/gtest.h>

#include <memory>
#include <numeric>
#include <string>
#include <tuple>
#include <vector>

#include "experiment/ceiling.h"
#include "experiment/run_job.h"
#include "experiment/table4.h"
#include "experiment/unseen_flights.h"
#include "sim/fire_realisation.h"
#include "tests/experiment/dynamic_records.h"

namespace farlab::experiment {
namespace {

using testing::spreading;

class UnseenCeiling : public ::testing::Test {
 protected:
  void SetUp() override { register_builtin_planners(registry_); }

  // A job on forest8 (8, 4, 2) on spreading fire, its fire seed and the planner's `seed`.
  static JobSpec job(std::uint64_t seed, const std::string& planner, const std::string& preset, int episodes,
                     int unseen) {
    JobSpec j;
    j.id = {"forest8", {8, 4, 2}, "", seed, planner, preset};
    j.budget = {episodes, 0};
    j.dynamics = spreading();
    j.unseen = unseen;
    return j;
  }

  // The job's planner as run_job makes and trains it, made again by hand.
  std::unique_ptr<Planner> trained(const JobSpec& j) const {
    auto planner =
        registry_.make(std::make_shared<const Field>(job_scenario(j)), job_values(registry_, j.id), j.id.seed);
    planner->train(j.budget, {}, {});
    return planner;
  }

  // The oracle's best preset made on the realisation itself, planned and flown there: the ceiling by hand.
  Metrics ceiling_by_hand(const Field& field, std::uint64_t fire_seed, std::uint64_t seed) const {
    auto oracle =
        registry_.make("oracle", std::make_shared<const Field>(fire_realisation(field, fire_seed)), seed, "best");
    oracle->train({}, {}, {});
    EXPECT_TRUE(oracle->summary().value("exact", false)) << "8 PoIs without flee: the timed search is exact";
    return greedy_episode(*oracle).metrics;
  }

  PlannerRegistry registry_;
};

// SPEC section 11: the ceiling is the best flight that lands, so no policy's landing flight on the
// same realisation rescues more.
TEST_F(UnseenCeiling, IsAtLeastEveryLandingFlightOfEveryPlannerOnEachRealisation) {
  constexpr int kRealisations = 6;
  int compared = 0;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const Field field(job_scenario(job(seed, "oracle", "best", 0, kRealisations)));
    const Ceiling ceiling = fly_ceiling(field, kRealisations, registry_, seed);
    EXPECT_TRUE(ceiling.exact);
    ASSERT_EQ(ceiling.flights.rescued.size(), static_cast<std::size_t>(kRealisations));
    EXPECT_EQ(ceiling.flights.returned, kRealisations) << "the ceiling always lands";
    for (int k = 1; k <= kRealisations; ++k) {
      const Metrics best = ceiling_by_hand(field, unseen_fire_seed(field, k), seed);
      EXPECT_EQ(ceiling.flights.rescued[k - 1], rescued_of(best)) << "seed " << seed << ", realisation " << k;
    }
    for (const auto& [planner, preset, episodes] : {std::tuple{"qlearning", "tuned", 3000},
                                                    {"ga", "tuned", 20},
                                                    {"oracle", "replan", 0},
                                                    {"oracle", "priority", 0}}) {
      const std::unique_ptr<Planner> p = trained(job(seed, planner, preset, episodes, kRealisations));
      for (int k = 1; k <= kRealisations; ++k) {
        const Metrics flown = greedy_episode(*p, fire_realisation(field, unseen_fire_seed(field, k))).metrics;
        if (!flown.returned) continue;
        ++compared;
        EXPECT_LE(rescued_of(flown), ceiling.flights.rescued[k - 1])
            << planner << " (" << preset << "), seed " << seed << ", realisation " << k;
      }
    }
  }
  EXPECT_GT(compared, 15) << "enough flights land to compare (22 of the 72 do)";
}

TEST_F(UnseenCeiling, TheReportsLeadingColumnsAgreeWithFlyingByHand) {
  constexpr int kRealisations = 5;
  CeilingCache ceilings;
  FrontCache fronts;
  std::vector<ResultRecord> records;
  std::vector<int> rescued, best;
  int lost = 0, landed = 0;
  for (std::uint64_t seed = 1; seed <= 2; ++seed) {
    const JobSpec q = job(seed, "qlearning", "tuned", 3000, kRealisations);
    records.push_back(*run_job(q, registry_, "test", ceilings, fronts, {}));
    records.push_back(*run_job(job(seed, "oracle", "best", 0, kRealisations), registry_, "test", ceilings, fronts, {}));
    // The ceiling's own job flies only the ceiling, the same as every other job of its field.
    EXPECT_FALSE(records.back().unseen);
    ASSERT_TRUE(records.back().ceiling && records[records.size() - 2].ceiling);
    EXPECT_EQ(records.back().ceiling->flights.rescued, records[records.size() - 2].ceiling->flights.rescued);

    const Field field(job_scenario(q));
    const std::unique_ptr<Planner> p = trained(q);
    for (int k = 1; k <= kRealisations; ++k) {
      const Metrics flown = greedy_episode(*p, fire_realisation(field, unseen_fire_seed(field, k))).metrics;
      rescued.push_back(rescued_of(flown));
      lost += flown.lost;
      landed += flown.returned;
      best.push_back(rescued_of(ceiling_by_hand(field, unseen_fire_seed(field, k), seed)));
    }
  }
  const Table4 t = make_table4(records, registry_);
  ASSERT_EQ(t.rows.size(), 2u);
  ASSERT_TRUE(t.rows[0].dynamic && t.rows[0].dynamic->unseen);
  EXPECT_FALSE(t.rows[1].dynamic->unseen) << "the ceiling's row: its unseen flights are the ceiling";
  const UnseenColumns& u = *t.rows[0].dynamic->unseen;
  const double n = rescued.size();
  const double sum = std::accumulate(rescued.begin(), rescued.end(), 0.0);
  const double best_sum = std::accumulate(best.begin(), best.end(), 0.0);
  EXPECT_EQ(u.flights, 2 * kRealisations);
  EXPECT_NEAR(u.rescued.mean, sum / n, 1e-12);
  EXPECT_NEAR(u.lost.mean, lost / n, 1e-12);
  EXPECT_EQ(u.returned, landed);
  ASSERT_TRUE(u.ceiling_share && u.foresight);
  EXPECT_DOUBLE_EQ(*u.ceiling_share, sum / best_sum);
  EXPECT_NEAR(u.foresight->mean, (best_sum - sum) / n, 1e-12);
  ASSERT_EQ(t.ceilings.size(), 1u);
  EXPECT_EQ(t.ceilings[0].exact, 2);
  EXPECT_NEAR(t.ceilings[0].flights.rescued.mean, best_sum / n, 1e-12);

  const std::string md = dynamic_markdown(t);
  const std::string header =
      "| Environment | PoI, fires, obstacles | planner | preset | flights | rescued | lost | landed | share of the "
      "ceiling | value of foresight | CR | SR | EC | note |";
  ASSERT_NE(md.find(header), std::string::npos) << md;
  EXPECT_LT(md.find(header), md.find("## On the fire it trained on")) << md;
  EXPECT_NE(md.find(fmt::format("| Forest 8 (8x8) | 8, 4, 2 | qlearning | tuned | {} | {:.2f} ± ", 2 * kRealisations,
                                sum / n)),
            std::string::npos)
      << md;
  EXPECT_NE(md.find(fmt::format("| {:.0f} % | {:.0f} % | {:.2f} ± ", 100.0 * landed / n, 100.0 * sum / best_sum,
                                (best_sum - sum) / n)),
            std::string::npos)
      << md;
  EXPECT_NE(
      md.find(fmt::format("| clairvoyant ceiling | oracle (best) | {} | {:.2f} ± ", 2 * kRealisations, best_sum / n)),
      std::string::npos)
      << md;
}

}  // namespace
}  // namespace farlab::experiment
