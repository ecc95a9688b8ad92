// The right of way between a fleet's UAVs (planners/fleet/right_of_way.h), on hand-placed UAVs.
#include "planners/fleet/right_of_way.h"

#include <gtest/gtest.h>

#include "tests/sim/ascii_field.h"

namespace farlab {
namespace {

using testing::ascii_field;

// UAV 0 on (1, 0), UAV 1 on (1, 1) below it, flown there from the base.
FleetState placed(const Field& field) {
  FleetState state(field);
  const auto fly = [&](Action a0, Action a1) {
    JointAction joint{};
    joint[0] = a0;
    joint[1] = a1;
    step(field, state, joint);
  };
  fly(Action::East, Action::North);  // UAV 1 stays on the base (off the field)
  fly(Action::East, Action::East);
  fly(Action::North, Action::South);  // UAV 0 stays on (2, 0)
  fly(Action::West, Action::Land);    // UAV 1 hovers
  return state;
}

Field two_uav_field(const std::vector<std::string>& rows) {
  Scenario s = ascii_field(rows);
  s.fleet = 2;
  return Field(s);
}

TEST(RightOfWay, AUavWaitsForALaterOneInItsWayThatMayMoveOn) {
  const Field field = two_uav_field({"B....", "O.O..", "....."});
  const FleetState state = placed(field);
  ASSERT_EQ(state.uav(0).cell, field.index({1, 0}));
  ASSERT_EQ(state.uav(1).cell, field.index({1, 1}));
  EXPECT_EQ(give_way(FleetPresent(field, state), state, 0, Action::South), Action::Land);
}

TEST(RightOfWay, AUavStepsAsideForALaterOneThatCanLeaveOnlyThroughItsCell) {
  // (1, 1) is walled in by obstacles but for (1, 0): UAV 1 can only come out where UAV 0 is, so
  // UAV 0 waiting for it to move would wait for ever.
  const Field field = two_uav_field({"B....", "O.O..", ".O..."});
  const FleetState state = placed(field);
  ASSERT_EQ(state.uav(1).cell, field.index({1, 1}));
  const FleetPresent present(field, state);
  EXPECT_EQ(give_way(present, state, 0, Action::South), Action::East);  // N is off the field
  EXPECT_EQ(give_way(present, state, 0, Action::East), Action::East);    // a free cell: as wanted
}

TEST(RightOfWay, AUavStepsAsideForAnEarlierOneThatStayed) {
  const Field field = two_uav_field({"B....", "O.O..", "....."});
  const FleetState state = placed(field);
  // UAV 1 wants UAV 0's cell, UAV 0 stayed: UAV 1 steps aside, south, the only free way.
  EXPECT_EQ(give_way(FleetPresent(field, state), state, 1, Action::North), Action::South);
}

}  // namespace
}  // namespace farlab
