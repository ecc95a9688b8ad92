#include "sim/observation.h"

#include <gtest/gtest.h>

#include <numeric>

#include "sim/episode_record.h"
#include "tests/sim/ascii_field.h"

namespace farlab {
namespace {

TEST(Observation, NoFlyCellsAreSeenAsObstacles) {
  const Field f(testing::ascii_field({"BX.", "..P"}));
  std::vector<float> obs(observation_size(f));
  write_observation(Present(f, start_episode(f)), obs);
  EXPECT_EQ(obs[static_cast<int>(ObservationPlane::Obstacle) * f.cell_count() + f.index({1, 0})], 1.0f);
}

// 1 if a waiting PoI of any class is seen on `c`.
float at_any_class(const std::vector<float>& obs, const Field& f, Cell c) {
  float seen = 0;
  for (ObservationPlane p :
       {ObservationPlane::UnvisitedHigh, ObservationPlane::UnvisitedModerate, ObservationPlane::UnvisitedLow})
    seen += obs[static_cast<int>(p) * f.cell_count() + f.index(c)];
  return seen;
}

TEST(Observation, PlanesMarkWhatTheFieldHolds) {
  // Fire (2,0); PoIs (1,0) HR, (0,4) LR with the default thresholds; obstacle (2,4).
  const Field f(testing::ascii_field({"BPF", "...", "...", "...", "P.O"}));
  ASSERT_EQ(observation_size(f), 7 * 15 + 1);
  EpisodeState s = start_episode(f);
  std::vector<float> obs(observation_size(f), -1.0f);
  write_observation(Present(f, s), obs);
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
  write_observation(Present(f, s), obs);
  EXPECT_EQ(at(ObservationPlane::UnvisitedHigh, {1, 0}), 0.0f);
  EXPECT_EQ(at(ObservationPlane::Uav, {1, 0}), 1.0f);
  EXPECT_EQ(at(ObservationPlane::Uav, {0, 0}), 0.0f);
  EXPECT_FLOAT_EQ(obs.back(), static_cast<float>((10.0 - 0.066) / 10.0));
}

Scenario spreading(Scenario s, double p_burn, bool flee) {
  Dynamics d;
  d.every = 1;
  d.p_burn = p_burn;
  d.seed = 7;
  d.flee = flee;
  s.dynamics = d;
  return s;
}

// "B.P.F" over "....." with p_burn 1: the tick after step 1 ignites (3, 0), (3, 1), (4, 1); the
// PoI at (2, 0), LR at the start, is then 1 from the fire (HR); the next tick burns it (lost).
TEST(Observation, ADynamicFieldShowsTheFireAndThePoisOfTheMoment) {
  const Field f(spreading(testing::ascii_field({"B.P.F", "....."}), 1.0, false));
  const auto at = [&](const std::vector<float>& obs, ObservationPlane p, Cell c) {
    return obs[static_cast<int>(p) * f.cell_count() + f.index(c)];
  };
  std::vector<float> obs(observation_size(f));
  const EpisodeRecord r = replay(f, std::vector<Action>{Action::South, Action::North});
  write_observation(Present(f, r.states[0]), obs);
  EXPECT_EQ(at(obs, ObservationPlane::Fire, {3, 0}), 0.0f);
  EXPECT_EQ(at(obs, ObservationPlane::UnvisitedModerate, {2, 0}), 1.0f);
  write_observation(Present(f, r.states[1]), obs);
  EXPECT_EQ(at(obs, ObservationPlane::Fire, {3, 0}), 1.0f);
  EXPECT_EQ(at(obs, ObservationPlane::Fire, {4, 1}), 1.0f);
  EXPECT_EQ(at(obs, ObservationPlane::UnvisitedModerate, {2, 0}), 0.0f);
  EXPECT_EQ(at(obs, ObservationPlane::UnvisitedHigh, {2, 0}), 1.0f);
  write_observation(Present(f, r.states[2]), obs);
  ASSERT_EQ(r.states[2].lost_count, 1);
  EXPECT_EQ(at(obs, ObservationPlane::Fire, {2, 0}), 1.0f);
  EXPECT_EQ(at(obs, ObservationPlane::UnvisitedHigh, {2, 0}), 0.0f);
}

// A fleeing PoI is seen where it stands now: (2, 1) flees the fire at (2, 2) north, to (2, 0).
TEST(Observation, AFleeingPoiIsSeenWhereItStands) {
  const Field f(spreading(testing::ascii_field({"B..", "..P", "..F"}), 0.0, true));
  EpisodeState s = start_episode(f);
  step(f, s, Action::East);
  std::vector<float> obs(observation_size(f));
  write_observation(Present(f, s), obs);
  ASSERT_EQ(f.cell(s.poi_cells[0]), (Cell{2, 0}));
  EXPECT_EQ(at_any_class(obs, f, {2, 0}), 1.0f);
  EXPECT_EQ(at_any_class(obs, f, {2, 1}), 0.0f);
}

}  // namespace
}  // namespace farlab
