#include "app/document.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "sim/scenario_file.h"
#include "tests/sim/temp_dir.h"

namespace farlab::app {
namespace {

Scenario small_scenario() {
  Scenario s;
  s.name = "document";
  s.width = s.height = 4;
  s.base = {0, 0};
  s.pois = {{3, 3}};
  return s;
}

TEST(Document, CompilesTheFieldOnlyAfterAChange) {
  Document d(small_scenario());
  ASSERT_TRUE(d.field());
  EXPECT_EQ(d.field()->poi_count(), 1);
  EXPECT_FALSE(d.sync()) << "nothing changed since construction";
  const std::shared_ptr<const Field> before = d.field();
  EXPECT_TRUE(d.editor().paint({2, 2}, Tool::Poi));
  EXPECT_EQ(d.field(), before) << "not before sync()";
  EXPECT_TRUE(d.sync());
  EXPECT_NE(d.field(), before);
  EXPECT_EQ(d.field()->poi_count(), 2);
  EXPECT_FALSE(d.sync());
}

TEST(Document, AnInvalidScenarioHasNoFieldAndSaysWhy) {
  Document d(small_scenario());
  Scenario bad = small_scenario();
  bad.base = {9, 9};
  d.replace(bad);
  EXPECT_TRUE(d.sync());
  EXPECT_EQ(d.field(), nullptr);
  EXPECT_NE(d.problem().find("base"), std::string::npos) << d.problem();
  d.editor().undo();
  EXPECT_TRUE(d.sync());
  EXPECT_TRUE(d.field());
  EXPECT_TRUE(d.problem().empty());
}

TEST(Document, IsDirtyFromAnEditUntilSavedAndBelongsToTheFileSaved) {
  Document d(small_scenario());
  EXPECT_FALSE(d.dirty());
  EXPECT_TRUE(d.path().empty());
  d.editor().paint({1, 1}, Tool::Fire);
  d.editor().end_stroke();
  EXPECT_TRUE(d.dirty());

  const farlab::testing::TempDir dir("farlab-document");
  const std::filesystem::path file = dir.path() / "saved.json";
  d.save(file);
  EXPECT_FALSE(d.dirty());
  EXPECT_EQ(d.path(), file);
  EXPECT_EQ(read_scenario_file(file), d.scenario());
  d.editor().undo();
  EXPECT_TRUE(d.dirty()) << "the file holds the fire";
}

TEST(Document, OpeningStartsCleanWithoutHistoryAndReplacingForgetsTheFile) {
  Document d(small_scenario());
  d.editor().paint({1, 1}, Tool::Fire);
  d.open(small_scenario(), "field.json");
  EXPECT_FALSE(d.dirty());
  EXPECT_FALSE(d.editor().can_undo());
  EXPECT_EQ(d.path(), "field.json");
  Scenario other = small_scenario();
  other.width = 6;
  d.replace(other);
  EXPECT_TRUE(d.path().empty()) << "a new field is not the file's";
  EXPECT_TRUE(d.dirty());
  EXPECT_TRUE(d.editor().can_undo());
}

TEST(Document, ASaveThatFailsKeepsThePathAndTheChange) {
  Document d(small_scenario());
  d.open(small_scenario(), "field.json");
  d.editor().paint({1, 1}, Tool::Fire);
  EXPECT_ANY_THROW(d.save("/no/such/folder/x.json"));
  EXPECT_EQ(d.path(), "field.json");
  EXPECT_TRUE(d.dirty());
}

}  // namespace
}  // namespace farlab::app
