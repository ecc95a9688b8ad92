#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "experiment/result_record.h"

namespace farlab::testing {

// The fire of the dynamic test records: every 5, p_burn 0.3, the wind to SE at 5 m/s.
inline Dynamics spreading() {
  Dynamics d;
  d.every = 5;
  d.p_burn = 0.3;
  d.wind_to = Wind::SE;
  d.wind_speed = 5;
  return d;
}

// A record on forest8 (4, 2, 0) with `rescued` of its 4 PoIs (HR at the start the first of them) and `lost`.
inline experiment::ResultRecord dynamic_record(std::uint64_t seed, const std::string& planner, int rescued, int lost) {
  experiment::ResultRecord r;
  r.id = {"forest8", {4, 2, 0}, "", seed, planner, planner == "oracle" ? "best" : "tuned"};
  r.program = "farlab-headless test";
  r.metrics.coverage = rescued / 4.0;
  r.metrics.lost = lost;
  r.metrics.visited = {1, 0, rescued - 1};
  r.dynamics = spreading();
  r.dynamics->seed = seed;
  r.start_risk = {experiment::StartRiskOutcome{1, 1, 0}, experiment::StartRiskOutcome{},
                  experiment::StartRiskOutcome{3, rescued - 1, lost}};
  return r;
}

// Flights on unseen fires: `count` of them with this coverage and lost (mean, std), `returned`
// landed, and the PoIs each rescued; SR 1 and EC 0.5 throughout.
inline experiment::UnseenFlights unseen_of(int count, MeanStd coverage, MeanStd lost, int returned,
                                           std::vector<int> rescued) {
  experiment::UnseenFlights u;
  u.count = count;
  u.coverage = coverage;
  u.lost = lost;
  u.safety = {1, 0};
  u.energy = {0.5, 0};
  u.returned = returned;
  u.rescued = std::move(rescued);
  return u;
}

}  // namespace farlab::testing
