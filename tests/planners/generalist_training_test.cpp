#include <gtest/gtest.h>

#include "planners/generalist/generalist_training.h"
#include "planners/oracle/exact_route.h"
#include "sim/generation.h"

namespace farlab {
namespace {

GeneralistTraining tiny() {
  GeneralistTraining t;
  t.fields = 6;
  t.epochs = 3;
  t.hidden = 8;
  t.batch = 4;
  t.exact_limit = 12;
  return t;
}

TEST(GeneralistTraining, TheSameCommandGivesTheSameModel) {
  const auto a = train_generalist(tiny(), "tiny", {}, {});
  const auto b = train_generalist(tiny(), "tiny", {}, {});
  ASSERT_TRUE(a && b);
  EXPECT_GT(a->training.at("samples").get<int>(), 0);
  EXPECT_EQ(a->file_text(), b->file_text());
  GeneralistTraining other = tiny();
  other.seed = 2;
  EXPECT_NE(train_generalist(other, "tiny", {}, {})->parameters(), a->parameters());
}

TEST(GeneralistTraining, StoppedTrainingGivesNoModel) {
  std::stop_source stop;
  stop.request_stop();
  EXPECT_FALSE(train_generalist(tiny(), "tiny", {}, stop.get_token()));
}

// The samples follow the oracle's route: one choice per PoI it takes, then home, each among
// candidates that hold the oracle's choice.
TEST(GeneralistTraining, SamplesFollowTheOraclesRoute) {
  GenerationRequest r;
  r.width = r.height = 6;
  r.counts = {5, 2, 1};
  r.seed = kFirstTrainingFieldSeed;
  const Field f(generate_scenario(r));
  const RouteProblem problem(f);
  const Route route = exact_route(problem, false);
  const std::vector<ImitationSample> samples = imitation_samples(f, 12);
  ASSERT_FALSE(samples.empty());
  EXPECT_LE(samples.size(), route.order.size() + 1);
  for (const ImitationSample& s : samples) {
    EXPECT_GT(s.features.rows(), 1);
    EXPECT_LT(s.chosen, s.features.rows());
  }
  EXPECT_TRUE(imitation_samples(f, 2).empty());  // more candidates than the limit
}

// Training fields are squares of side 6 to 12 with 4 to 24 PoIs.
TEST(GeneralistTraining, TrainingFieldsHaveTheDocumentedSizes) {
  Rng rng(1);
  for (int i = 0; i < 50; ++i) {
    const Scenario s = training_scenario(rng);
    EXPECT_GE(s.width, 6);
    EXPECT_LE(s.width, 12);
    EXPECT_GE(s.pois.size(), 4u);
    EXPECT_LE(s.pois.size(), 24u);
  }
}

}  // namespace
}  // namespace farlab
