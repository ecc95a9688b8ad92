#include "planners/qlearning/table_memory.h"

#include <gtest/gtest.h>

#include <cmath>

#include "planners/qlearning/qlearning_planner.h"
#include "sim/generation.h"
#include "tests/planners/builtin_values.h"
#include "tests/sim/ascii_field.h"

namespace farlab {
namespace {

TEST(QTableMemory, BoundIsTheSmallerOfStateSpaceAndStepsTaken) {
  // 5 cells a flight can stand on (the base included) times 2^2 visited sets: 20 states.
  const Field f(testing::ascii_field({"B.PX", "P.FX"}));
  EXPECT_EQ(q_table_state_bound(f, 1000000), 20);
  EXPECT_EQ(q_table_state_bound(f, 0), 0);
  GenerationRequest r;
  r.width = r.height = 12;
  r.counts = {64, 0, 0};
  // 2^64 visited sets, but CE / E_base = 181.8: at most 182 steps, so 183 states an episode.
  EXPECT_EQ(q_table_state_bound(Field(generate_scenario(r)), 10), 10 * 183);
}

TEST(QTableMemory, ABigFieldIsRefusedBeforeTrainingInOneLine) {
  GenerationRequest r;
  r.width = r.height = 64;
  r.counts = {150, 40, 40};
  r.params.CE = 1000;  // 18182 steps an episode
  auto field = std::make_shared<const Field>(generate_scenario(r));
  ASSERT_GT(q_table_state_bound(*field, 100000000) * q_table_bytes_per_state(), available_memory_bytes());
  QLearningPlanner planner(field, testing::values_of("qlearning", "tuned"), 1);
  try {
    planner.train({100000000, 0}, {}, {});
    FAIL() << "trained";
  } catch (const std::invalid_argument& e) {
    const std::string message = e.what();
    EXPECT_TRUE(message.starts_with("qlearning: its Q-table could grow to 1.82e+12 states (")) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos);
  }
  EXPECT_TRUE(planner.records().empty());
}

}  // namespace
}  // namespace farlab
