#include "app/command_table.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace farlab::app {
namespace {

constexpr Key kZ{90, "Z"};
constexpr Key kY{89, "Y"};

struct Counted {
  int undone = 0, redone = 0;
  bool can_redo = true;
  CommandTable table;

  Counted() {
    table.add("undo", "Undo", [this] { ++undone; }).on({{kZ, true}});
    table.add("redo", "Redo", [this] { ++redone; }).on({{kY, true}, {kZ, true, true}}).when([this] {
      return can_redo;
    });
  }
};

TEST(CommandTable, NamesShortcutsAsTheMenuShowsThem) {
  Counted c;
  EXPECT_EQ(c.table.get("undo").keys(), "Ctrl+Z");
  EXPECT_EQ(c.table.get("redo").keys(), "Ctrl+Y, Ctrl+Shift+Z");
  EXPECT_EQ(to_string(Shortcut{kY}), "Y");
  EXPECT_EQ(c.table.all().size(), 2u);
}

TEST(CommandTable, RunsOnlyEnabledCommands) {
  Counted c;
  EXPECT_TRUE(c.table.run("redo"));
  c.can_redo = false;
  EXPECT_FALSE(c.table.run("redo"));
  EXPECT_EQ(c.redone, 1);
  EXPECT_THROW(c.table.get("no-such-command"), std::out_of_range);
}

TEST(CommandTable, AKeyRunsTheCommandWithExactlyItsModifiers) {
  Counted c;
  const auto pressing = [](Key key) { return [key](const Shortcut& s) { return s.key.code == key.code; }; };
  EXPECT_TRUE(c.table.dispatch(pressing(kZ), true, false));
  EXPECT_EQ(c.undone, 1);
  EXPECT_EQ(c.redone, 0);
  EXPECT_TRUE(c.table.dispatch(pressing(kZ), true, true)) << "Ctrl+Shift+Z is redo, not undo";
  EXPECT_EQ(c.undone, 1);
  EXPECT_EQ(c.redone, 1);
  EXPECT_FALSE(c.table.dispatch(pressing(kZ), false, false)) << "Z alone is no shortcut";
  c.can_redo = false;
  EXPECT_FALSE(c.table.dispatch(pressing(kY), true, false));
  EXPECT_EQ(c.redone, 1);
}

TEST(CommandTable, RefusesATwiceAddedIdOrACommandThatDoesNothing) {
  Counted c;
  EXPECT_THROW(c.table.add("undo", "Undo again", [] {}), std::invalid_argument);
  EXPECT_THROW(c.table.add("nothing", "Nothing", nullptr), std::invalid_argument);
}

}  // namespace
}  // namespace farlab::app
