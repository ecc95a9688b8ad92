#include "sim/field_check.h"

#include <gtest/gtest.h>

#include "tests/sim/ascii_field.h"

namespace farlab {
namespace {

using testing::ascii_field;

const FieldIssue* find(const std::vector<FieldIssue>& issues, FieldIssueKind kind) {
  for (const auto& i : issues)
    if (i.kind == kind) return &i;
  return nullptr;
}

TEST(FieldCheck, SolvableFieldHasNoIssues) { EXPECT_TRUE(check_field(ascii_field({"B.P", ".F.", "P.."})).empty()); }

TEST(FieldCheck, UnreachablePoisAreListed) {
  const auto issues = check_field(ascii_field({"B.O.", "..OP", "OOO.", "P..."}));
  const FieldIssue* i = find(issues, FieldIssueKind::UnreachablePoi);
  ASSERT_NE(i, nullptr);
  EXPECT_EQ(i->cells, (std::vector<Cell>{{3, 1}, {0, 3}}));
  EXPECT_EQ(i->message, "PoIs have no fire- and obstacle-free path from the base: (3, 1), (0, 3)");
  EXPECT_EQ(find(issues, FieldIssueKind::BaseWalledIn), nullptr);
}

TEST(FieldCheck, BaseWalledIn) {
  const auto issues = check_field(ascii_field({"BF.", "O.P", "..."}));
  const FieldIssue* i = find(issues, FieldIssueKind::BaseWalledIn);
  ASSERT_NE(i, nullptr);
  EXPECT_EQ(i->cells, (std::vector<Cell>{{0, 0}, {1, 0}, {0, 1}}));
  EXPECT_EQ(i->message, "the base at (0, 0) is walled in by fire or obstacles on every side");
  ASSERT_NE(find(issues, FieldIssueKind::UnreachablePoi), nullptr);
}

TEST(FieldCheck, PoiOnABlockedCell) {
  Scenario s = ascii_field({"B.F", "...", "..."});
  s.pois = {{2, 0}, {0, 0}, {1, 1}};
  const auto issues = check_field(s);
  const FieldIssue* i = find(issues, FieldIssueKind::PoiOnBlockedCell);
  ASSERT_NE(i, nullptr);
  EXPECT_EQ(i->cells, (std::vector<Cell>{{2, 0}, {0, 0}}));
  EXPECT_EQ(issues.size(), 1u);
}

TEST(FieldCheck, PoiBeyondTheBatteryEvenAlone) {
  Params p;
  // (3, 0) is 3 steps out: 6 flight steps and a visit before landing need 6 * 0.055 + 0.011 = 0.341.
  p.CE = 0.341;
  EXPECT_EQ(find(check_field(ascii_field({"BP.P", "...."}, p)), FieldIssueKind::PoiBeyondBattery)->cells,
            (std::vector<Cell>{{3, 0}}));
  p.CE = 0.3411;  // just enough: the landing step may use the last of it
  EXPECT_TRUE(check_field(ascii_field({"BP.P", "...."}, p)).empty());
}

TEST(FieldCheck, PoiBeyondTheStepCap) {
  Params p;
  p.max_steps = 6;  // (3, 0) needs 7 steps with the landing
  const auto issues = check_field(ascii_field({"BP.P", "...."}, p));
  const FieldIssue* i = find(issues, FieldIssueKind::PoiBeyondBattery);
  ASSERT_NE(i, nullptr);
  EXPECT_EQ(i->cells, (std::vector<Cell>{{3, 0}}));
  EXPECT_NE(i->message.find("max_steps 6"), std::string::npos);
}

}  // namespace
}  // namespace farlab
