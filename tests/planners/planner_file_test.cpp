#include "planners/planner_file.h"

#include <gtest/gtest.h>

#include <cmath>

#include "../sim/temp_dir.h"
#include "planners/registry.h"
#include "sim/atomic_write.h"
#include "sim/file_error.h"
#include "small_field.h"

namespace farlab {
namespace {

class PlannerFile : public ::testing::Test {
 protected:
  PlannerFile() {
    register_builtin_planners(registry_);
    trained_ = registry_.make("qlearning", field_, 3);
    trained_->train({.episodes = 2000}, {}, {});
  }

  std::filesystem::path write(const std::string& name, const std::string& text) const {
    const std::filesystem::path path = dir_.path() / name;
    write_file_atomically(path, text);
    return path;
  }

  PlannerRegistry registry_;
  std::shared_ptr<const Field> field_ = testing::small_learning_field();
  std::unique_ptr<Planner> trained_;
  testing::TempDir dir_{"farlab-planner-file"};
};

TEST_F(PlannerFile, RoundTripFliesAndValuesAsTrained) {
  const auto path = write("q.json", planner_file_text(*trained_));
  const std::unique_ptr<Planner> read = read_planner_file(path, field_, registry_);
  EXPECT_EQ(read->name(), "qlearning");
  EXPECT_EQ(greedy_actions(*read), greedy_actions(*trained_));
  const EpisodeState start = start_episode(*field_);
  const std::vector<double> read_values = read->inspect(start).value, trained_values = trained_->inspect(start).value;
  ASSERT_EQ(read_values.size(), trained_values.size());
  for (std::size_t i = 0; i < read_values.size(); ++i) {
    if (std::isnan(trained_values[i])) {
      EXPECT_TRUE(std::isnan(read_values[i])) << "cell " << i;
    } else {
      EXPECT_EQ(read_values[i], trained_values[i]) << "cell " << i;
    }
  }
}

TEST_F(PlannerFile, ThePresetAndTheValuesSetComeBack) {
  PlannerValues values = registry_.at("ddqn").values("paper");
  values.set("hidden_units", "8");
  values.set("eval_interval", "3");
  const auto ddqn = registry_.make(field_, values, 4);
  ddqn->train({.episodes = 3}, {}, {});
  const auto path = write("d.json", planner_file_text(*ddqn));
  const std::unique_ptr<Planner> read = read_planner_file(path, field_, registry_);
  EXPECT_EQ(read->preset(), "paper");
  EXPECT_EQ(read->values(), values);
  EXPECT_EQ(greedy_actions(*read), greedy_actions(*ddqn));
}

TEST_F(PlannerFile, AnUnknownPresetIsRefused) {
  nlohmann::json file = nlohmann::json::parse(planner_file_text(*trained_));
  file["preset"] = "fast";
  EXPECT_THROW(
      {
        try {
          read_planner_file(write("q.json", file.dump()), field_, registry_);
        } catch (const std::invalid_argument& e) {
          EXPECT_STREQ(e.what(), "qlearning: unknown preset 'fast' (known: tuned, tuned-no-polish, paper)");
          throw;
        }
      },
      std::invalid_argument);
}

TEST_F(PlannerFile, AnotherScenarioIsRefused) {
  const auto path = write("q.json", planner_file_text(*trained_));
  Scenario other = field_->scenario();
  other.name = "other";
  EXPECT_THROW(
      {
        try {
          read_planner_file(path, std::make_shared<const Field>(other), registry_);
        } catch (const std::invalid_argument& e) {
          EXPECT_STREQ(e.what(), ("trained on scenario " + field_->scenario().name + ", not on other").c_str());
          throw;
        }
      },
      std::invalid_argument);
  Scenario changed = field_->scenario();
  changed.params.CE = 9;
  EXPECT_THROW(read_planner_file(path, std::make_shared<const Field>(changed), registry_), std::invalid_argument)
      << "the same name with other parameters is another field";
}

TEST_F(PlannerFile, AFileOfAnotherKindIsAFileError) {
  EXPECT_THROW(read_planner_file(write("raw.json", trained_->save().dump()), field_, registry_), FileError)
      << "a bare Planner::save() has no format";
  EXPECT_THROW(read_planner_file(write("bad.json", "{"), field_, registry_), FileError);
}

}  // namespace
}  // namespace farlab
