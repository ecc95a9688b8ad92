#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "experiment/result_record.h"
#include "experiment/results_log.h"
#include "sim/file_error.h"
#include "sim/json_reader.h"

namespace farlab::experiment {
namespace {

namespace fs = std::filesystem;

ResultRecord record(std::uint64_t seed, const std::string& planner = "qlearning") {
  ResultRecord r;
  r.id = {"forest8", {4, 2, 0}, "", seed, planner, planner == "oracle" ? "best" : "tuned"};
  r.program = "farlab-headless test";
  r.scenario = "forest8-4-2-0-s" + std::to_string(seed);
  r.budget = {2000, 0};
  r.metrics.coverage = 0.75;
  r.metrics.safety = 1;
  r.metrics.energy = 0.8125 + 0.001 * static_cast<double>(seed);
  r.metrics.steps = 31;
  r.metrics.returned = true;
  r.metrics.reward = 4.5;
  r.metrics.rescue_step[0] = 3.5;
  r.episodes_trained = 2000;
  r.train_seconds = 0.25;
  if (planner == "oracle") r.summary = {{"exact", true}};
  return r;
}

TEST(ResultLine, OneLineThatReadsBack) {
  const ResultRecord r = record(3, "oracle");
  const std::string line = result_line(r);
  ASSERT_EQ(line.back(), '\n');
  EXPECT_EQ(line.find('\n'), line.size() - 1);
  const nlohmann::json j = nlohmann::json::parse(line);
  for (const char* key :
       {"format",         "program", "preset",       "configuration", "scenario",         "seed",          "planner",
        "planner_preset", "budget",  "coverage",     "safety",        "energy",           "steps",         "collisions",
        "returned",       "reward",  "reward_parts", "rescue_step",   "episodes_trained", "train_seconds", "exact"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["rescue_step"]["HR"], 3.5);
  EXPECT_TRUE(j["rescue_step"]["MR"].is_null());
  const ResultRecord back = record_from_json(j, "results.jsonl");
  EXPECT_EQ(back.id, r.id);
  EXPECT_EQ(back.metrics.energy, r.metrics.energy);
  EXPECT_EQ(back.budget.episodes, 2000);
  EXPECT_EQ(exact_of(back), true);
  EXPECT_EQ(exact_of(record(3)), std::nullopt);
}

TEST(ResultLine, TheBestReturnReadsBackAndOldLinesHaveNone) {
  ResultRecord r = record(3, "qlearning");
  EXPECT_FALSE(record_from_json(nlohmann::json::parse(result_line(r)), "results.jsonl").best_return);
  r.best_return = BestReturn{12.5, 0.75, true};
  const nlohmann::json j = nlohmann::json::parse(result_line(r));
  EXPECT_EQ(j["best_return"]["reward"], 12.5);
  const ResultRecord back = record_from_json(j, "results.jsonl");
  ASSERT_TRUE(back.best_return);
  EXPECT_EQ(back.best_return->reward, 12.5);
  EXPECT_EQ(back.best_return->energy, 0.75);
  EXPECT_TRUE(back.best_return->exact);
  EXPECT_FALSE(back.summary.contains("best_return"));
}

TEST(ResultsLog, ACutShortLastLineIsLeftOutWithAWarning) {
  const std::string good = result_line(record(1)) + result_line(record(2));
  const std::string cut = result_line(record(3)).substr(0, 40);
  const ResultsLog log = parse_results_log(good + cut, "r.jsonl");
  EXPECT_EQ(log.records.size(), 2u);
  EXPECT_TRUE(log.damaged_end);
  EXPECT_EQ(log.good_bytes, good.size());
  ASSERT_EQ(log.warnings.size(), 1u);
  EXPECT_NE(log.warnings[0].find("r.jsonl: line 3: cut short"), std::string::npos) << log.warnings[0];

  // A whole line but no line end: the write may have stopped just short of it.
  const std::string whole = result_line(record(3));
  EXPECT_TRUE(parse_results_log(good + whole.substr(0, whole.size() - 1), "r.jsonl").damaged_end);
  // A complete last line that is not a result.
  const ResultsLog garbage = parse_results_log(good + "{\"planner\": 3}\n", "r.jsonl");
  EXPECT_TRUE(garbage.damaged_end);
  EXPECT_EQ(garbage.good_bytes, good.size());
  // An intact file.
  const ResultsLog intact = parse_results_log(good + whole, "r.jsonl");
  EXPECT_FALSE(intact.damaged_end);
  EXPECT_EQ(intact.records.size(), 3u);
  EXPECT_EQ(intact.good_bytes, (good + whole).size());
  EXPECT_TRUE(intact.warnings.empty());
}

TEST(ResultsLog, ABadLineBeforeTheEndIsAnError) {
  const std::string text = result_line(record(1)) + "{oops\n" + result_line(record(2));
  try {
    parse_results_log(text, "r.jsonl");
    FAIL() << "no error";
  } catch (const FileError& e) {
    EXPECT_STREQ(e.what(), "r.jsonl: line 2: is not a JSON object");
  }
  nlohmann::json missing = nlohmann::json::parse(result_line(record(1)));
  missing.erase("energy");
  try {
    parse_results_log(missing.dump() + "\n" + result_line(record(2)), "r.jsonl");
    FAIL() << "no error";
  } catch (const FileError& e) {
    EXPECT_STREQ(e.what(), "r.jsonl: line 1: energy: is missing");
  }
}

TEST(ResultsLog, ARepeatedJobKeepsItsFirstLine) {
  ResultRecord again = record(1);
  again.metrics.energy = 0.1;
  const ResultsLog log = parse_results_log(result_line(record(1)) + result_line(record(2)) + result_line(again), "r");
  ASSERT_EQ(log.records.size(), 2u);
  EXPECT_EQ(log.records[0].metrics.energy, record(1).metrics.energy);
  ASSERT_EQ(log.warnings.size(), 1u);
  EXPECT_NE(log.warnings[0].find("line 3: repeats the job of line 1"), std::string::npos) << log.warnings[0];
}

class Appender : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("farlab-appender-" + std::to_string(::getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(Appender, AppendsCutsAndLocks) {
  const fs::path file = dir_ / "results.jsonl";
  {
    ResultsAppender a(file);
    a.append(result_line(record(1)));
    a.append(result_line(record(2)).substr(0, 30));  // as a killed writer would leave it
    // A second experiment on the same folder is refused while the first holds it.
    EXPECT_THROW(ResultsAppender{file}, std::runtime_error);
  }
  ResultsAppender a(file);
  const ResultsLog log = read_results_log(file);
  ASSERT_TRUE(log.damaged_end);
  a.truncate(log.good_bytes);
  a.append(result_line(record(2)));
  EXPECT_EQ(read_file_bytes(file), result_line(record(1)) + result_line(record(2)));
  EXPECT_TRUE(read_results_log(dir_ / "none.jsonl").records.empty());
}

}  // namespace
}  // namespace farlab::experiment
