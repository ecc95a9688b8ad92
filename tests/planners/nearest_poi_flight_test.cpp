// NearestPoiFlight, a planned flight's way on where its plan has no step: the nearest waiting PoI
// the battery still brings the UAV home from, else home.
#include "planners/nearest_poi_flight.h"

#include <gtest/gtest.h>

#include "sim/episode_record.h"
#include "tests/sim/ascii_field.h"

namespace farlab {
namespace {

using testing::ascii_field;

TEST(NearestPoiFlight, FliesTowardTheNearestWaitingPoi) {
  const Field field(ascii_field({"B..P", "....", "P..."}));
  const NearestPoiFlight flight(field);
  const EpisodeState s = start_episode(field);
  EXPECT_EQ(flight.act(Present(field, s)), Action::South);  // 2 steps to (0, 2), 3 to (3, 0)
}

TEST(NearestPoiFlight, GoesHomeWhenTheBatteryCannotBringItBackFromThePoi) {
  const Field field(ascii_field({"BP......P", "........."}));
  const NearestPoiFlight flight(field);
  EpisodeState s = start_episode(field);
  for (int k = 0; k < 4; ++k) step(field, s, Action::East);  // on (4, 0), the near PoI rescued
  EXPECT_EQ(flight.act(Present(field, s)), Action::East);
  // 4 moves there and 8 back cost 12 E_base and one visit: 0.671 of the battery.
  s.battery = 0.6;
  EXPECT_EQ(flight.act(Present(field, s)), Action::West);
  s.battery = 0.68;
  EXPECT_EQ(flight.act(Present(field, s)), Action::East);
}

TEST(NearestPoiFlight, AloneRescuesEveryPoiAndLands) {
  const Field field(ascii_field({"B...P.", ".OO...", "P..F.P", "...P.."}));
  const NearestPoiFlight flight(field);
  const EpisodeRecord record = fly(field, [&](const EpisodeState& s) { return flight.act(Present(field, s)); });
  EXPECT_EQ(record.metrics.coverage, 1.0);
  EXPECT_TRUE(record.metrics.returned);
  EXPECT_EQ(record.metrics.collisions, 0);
}

}  // namespace
}  // namespace farlab
