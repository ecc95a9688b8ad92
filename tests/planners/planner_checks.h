#pragma once

#include <gtest/gtest.h>

#include <chrono>
#include <functional>
#include <memory>
#include <stop_token>

#include "planners/planner.h"

namespace farlab::testing {

using MakePlanner = std::function<std::unique_ptr<Planner>(std::uint64_t seed)>;

// Same seed, same training: the same saved planner and the same greedy flight; save() then
// load() into a fresh planner gives the same greedy actions and inspection values.
inline void expect_deterministic_and_round_trip(const MakePlanner& make, int episodes) {
  auto a = make(5), b = make(5);
  a->train({episodes, 0}, {}, {});
  b->train({episodes, 0}, {}, {});
  EXPECT_EQ(a->save(), b->save());
  EXPECT_EQ(greedy_actions(*a), greedy_actions(*b));

  auto c = make(6);
  c->load(nlohmann::json::parse(a->save().dump()));
  EXPECT_EQ(greedy_actions(*c), greedy_actions(*a));
  const EpisodeState start = start_episode(a->field());
  const CellOverlay ia = a->inspect(start), ic = c->inspect(start);
  EXPECT_EQ(ia.greedy, ic.greedy);
  ASSERT_EQ(ia.value.size(), ic.value.size());
  for (std::size_t i = 0; i < ia.value.size(); ++i) {
    if (!std::isnan(ia.value[i])) {
      EXPECT_EQ(ia.value[i], ic.value[i]) << i;
    }
  }
  EXPECT_THROW(c->load(nlohmann::json{{"planner", "someone else"}}), std::invalid_argument);
}

// Records, progress and the extra columns line up; a stop request ends training after the
// episode that asked for it, and a time budget ends it promptly; both keep what was learnt.
inline void expect_budget_progress_and_stop(const MakePlanner& make) {
  auto p = make(1);
  int calls = 0;
  p->train({4, 0},
           [&](const TrainingProgress& pr) {
             ++calls;
             EXPECT_EQ(pr.episode, calls);
             EXPECT_EQ(pr.total_episodes, 4);
             ASSERT_NE(pr.last, nullptr);
             EXPECT_EQ(pr.last->extra.size(), p->extra_columns().size());
           },
           {});
  EXPECT_EQ(calls, 4);
  ASSERT_EQ(p->records().size(), 4u);
  EXPECT_EQ(p->records().back().episode, 4);

  std::stop_source stop;
  p->train(
      {1000000, 0},
      [&](const TrainingProgress& pr) {
        if (pr.episode == 6) stop.request_stop();
      },
      stop.get_token());
  EXPECT_EQ(p->records().size(), 6u);
  EXPECT_FALSE(greedy_actions(*p).empty());

  const auto t0 = std::chrono::steady_clock::now();
  p->train({100000000, 0.2}, {}, {});
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 5.0);
  EXPECT_GT(p->records().size(), 6u);
}

}  // namespace farlab::testing
