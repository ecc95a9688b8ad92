#include "sim/observation.h"

#include <gtest/gtest.h>

#include <numeric>

#include "tests/sim/ascii_field.h"

namespace farlab {
namespace {

TEST(Observation, PlanesMarkWhatTheFieldHolds) {
  // Fire (2,0); PoIs (1,0) HR, (0,4) LR with the default thresholds; obstacle (2,4).
  const Field f(testing::ascii_field({"BPF", "...", "...", "...", "P.O"}));
  ASSERT_EQ(observation_size(f), 7 * 15 + 1);
  EpisodeState s = start_episode(f);
  std::vector<float> obs(observation_size(f), -1.0f);
  write_observation(f, s, obs);
  const auto at = [&](ObservationPlane p, Cell c) { return obs[static_cast<int>(p) * 15 + f.index(c)]; };
  EXPECT_EQ(at(ObservationPlane::Fire, {2, 0}), 1.0f);
  EXPECT_EQ(at(ObservationPlane::Obstacle, {2, 4}), 1.0f);
  EXPECT_EQ(at(ObservationPlane::UnvisitedHigh, {1, 0}), 1.0f);
  EXPECT_EQ(at(ObservationPlane::UnvisitedLow, {0, 4}), 1.0f);
  EXPECT_EQ(at(ObservationPlane::Uav, {0, 0}), 1.0f);
  EXPECT_EQ(at(ObservationPlane::Base, {0, 0}), 1.0f);
  EXPECT_EQ(obs.back(), 1.0f);
  EXPECT_EQ(std::accumulate(obs.begin(), obs.end(), 0.0f), 7.0f);

  step(f, s, Action::East);  // visits the HR PoI
  write_observation(f, s, obs);
  EXPECT_EQ(at(ObservationPlane::UnvisitedHigh, {1, 0}), 0.0f);
  EXPECT_EQ(at(ObservationPlane::Uav, {1, 0}), 1.0f);
  EXPECT_EQ(at(ObservationPlane::Uav, {0, 0}), 0.0f);
  EXPECT_FLOAT_EQ(obs.back(), static_cast<float>((10.0 - 0.066) / 10.0));
}

}  // namespace
}  // namespace farlab
