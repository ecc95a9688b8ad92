#include "sim/dynamics_request.h"

#include <gtest/gtest.h>

namespace farlab {
namespace {

TEST(DynamicsRequest, NothingAskedIsAStaticField) { EXPECT_FALSE(requested_dynamics({}, 7).has_value()); }

TEST(DynamicsRequest, WhatIsNotGivenTakesSpecsDefaultsAndTheSeedTheCallersSeed) {
  DynamicsRequest r;
  r.p_burn = 0.35;
  r.wind_to = "SW";
  const auto d = requested_dynamics(r, 42);
  ASSERT_TRUE(d.has_value());
  Dynamics expected;
  expected.p_burn = 0.35;
  expected.wind_to = Wind::SW;
  expected.seed = 42;
  EXPECT_EQ(*d, expected);
  r.fire_seed = 5;
  EXPECT_EQ(requested_dynamics(r, 42)->seed, 5u);
  DynamicsRequest spread;
  spread.dynamic = true;
  EXPECT_EQ(requested_dynamics(spread, 3), Dynamics{.seed = 3});
  DynamicsRequest flee;
  flee.flee = true;
  EXPECT_TRUE(requested_dynamics(flee, 0)->flee);
}

TEST(DynamicsRequest, ABadValueIsNamedAsTheScenarioFileNamesIt) {
  const auto problem = [](auto ask) {
    DynamicsRequest r;
    ask(r);
    try {
      requested_dynamics(r, 0);
    } catch (const BadDynamicsRequest& e) {
      return e.problem().field + ": " + e.problem().message + " | " + e.what();
    }
    return std::string("accepted");
  };
  EXPECT_EQ(problem([](DynamicsRequest& r) { r.wind_to = "up"; }),
            "wind_to: must be N, NE, E, SE, S, SW, W or NW | wind_to: must be N, NE, E, SE, S, SW, W or NW");
  EXPECT_EQ(problem([](DynamicsRequest& r) { r.every = 0; }), "every: must be at least 1 | every: must be at least 1");
  EXPECT_EQ(problem([](DynamicsRequest& r) { r.p_burn = -0.1; }).substr(0, 8), "p_burn: ");
}

}  // namespace
}  // namespace farlab
