#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <tuple>

#include "experiment/paper_table4.h"
#include "experiment/table4.h"

namespace farlab::experiment {
namespace {

ResultRecord record(const std::string& preset, Configuration c, std::uint64_t seed, const std::string& planner,
                    const std::string& planner_preset, double energy, double coverage, bool exact = false) {
  ResultRecord r;
  r.id = {preset, c, "", seed, planner, planner_preset};
  r.program = "farlab-headless test";
  r.metrics.energy = energy;
  r.metrics.coverage = coverage;
  r.metrics.safety = 1;
  r.metrics.returned = coverage > 0.5;
  if (planner == "oracle") r.summary = {{"exact", exact}};
  return r;
}

class Table : public ::testing::Test {
 protected:
  void SetUp() override { register_builtin_planners(registry_); }
  PlannerRegistry registry_;
};

TEST_F(Table, MeansAndSampleDeviationsPerRowInThePapersOrder) {
  const std::vector<ResultRecord> records = {
      record("forest10", {8, 4, 0}, 1, "qlearning", "tuned", 0.7, 1.0),
      record("forest8", {4, 2, 0}, 2, "oracle", "best", 0.9, 1.0, true),
      record("forest8", {4, 2, 0}, 1, "qlearning", "paper", 0.5, 0.25),
      record("forest8", {4, 2, 0}, 1, "oracle", "best", 0.8, 1.0, false),
      record("forest8", {16, 8, 4}, 1, "qlearning", "tuned", 0.6, 0.75),
      record("forest8", {4, 2, 0}, 1, "qlearning", "tuned", 0.5, 1.0),
      record("forest8", {4, 2, 0}, 2, "qlearning", "tuned", 0.75, 0.5),
  };
  const Table4 t = make_table4(records, registry_);
  ASSERT_EQ(t.rows.size(), 5u);
  EXPECT_EQ(t.jobs, 7u);
  // forest8 before forest10; (16, 8, 4) before (4, 2, 0); qlearning's tuned, then paper, then the oracle.
  EXPECT_EQ(t.rows[0].configuration, (Configuration{16, 8, 4}));
  EXPECT_EQ(t.rows[1].planner_preset, "tuned");
  EXPECT_EQ(t.rows[2].planner_preset, "paper");
  EXPECT_EQ(t.rows[3].planner, "oracle");
  EXPECT_EQ(t.rows[4].preset, "forest10");

  const Table4Row& q = t.rows[1];
  EXPECT_EQ(q.seeds, 2);
  EXPECT_EQ(q.energy.mean, 0.625);
  EXPECT_DOUBLE_EQ(q.energy.std, 0.125 * std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(q.coverage.mean, 0.75);
  EXPECT_EQ(q.returned, 1);
  EXPECT_FALSE(q.exact);
  ASSERT_TRUE(q.paper);
  EXPECT_EQ(q.paper->energy, 0.86);
  EXPECT_EQ(t.rows[2].seeds, 1);
  EXPECT_EQ(t.rows[2].energy.std, 0);
  EXPECT_EQ(t.rows[3].exact, 1);
  EXPECT_FALSE(t.rows[3].paper);

  const std::string md = table4_markdown(t);
  EXPECT_NE(md.find("| Forest 8 (8x8) | 16, 8, 4 | qlearning | tuned | 1 | 0.600 ± 0.000 | 1.000 ± 0.000 | 0.750 ± "
                    "0.000 | 1 | 0.73 | 1.00 | 0.90 |  |\n"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("|  | 4, 2, 0 | qlearning | tuned | 2 | 0.625 ± 0.177 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| oracle | best | 2 | 0.850 ± 0.071 | 1.000 ± 0.000 | 1.000 ± 0.000 | 2 |  |  |  | ceiling; "
                    "exact 1 of 2 |"),
            std::string::npos)
      << md;
  const std::string csv = table4_csv(t);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 6);
  EXPECT_NE(csv.find("\nforest8,4,2,0,,qlearning,tuned,2,0.625,"), std::string::npos) << csv;
}

TEST_F(Table, TheSameBitForBitWhateverTheOrderOfTheLines) {
  std::vector<ResultRecord> records;
  std::mt19937_64 values(5);
  for (std::uint64_t seed = 1; seed <= 50; ++seed)
    for (const char* planner : {"qlearning", "oracle"})
      records.push_back(record("forest10", {16, 8, 4}, seed, planner, planner[0] == 'o' ? "best" : "tuned",
                               std::ldexp(static_cast<double>(values() >> 11), -53),
                               std::ldexp(static_cast<double>(values() >> 11), -53)));
  const std::string md = table4_markdown(make_table4(records, registry_));
  const std::string csv = table4_csv(make_table4(records, registry_));
  std::mt19937 shuffle(11);
  for (int i = 0; i < 5; ++i) {
    std::shuffle(records.begin(), records.end(), shuffle);
    EXPECT_EQ(table4_markdown(make_table4(records, registry_)), md);
    EXPECT_EQ(table4_csv(make_table4(records, registry_)), csv);
  }
}

TEST_F(Table, EveryStaticRowBesideBothOptima) {
  // Two fields; the oracle's best flight (EC 0.8, 0.6) and the best return (return 10 and 20, EC
  // 0.7 and 0.5, proven on the first) on each. Q-learning: EC 0.75 and 0.5, return 9.9 and 20.
  std::vector<ResultRecord> records = {
      record("forest8", {16, 8, 4}, 1, "qlearning", "tuned", 0.75, 1.0),
      record("forest8", {16, 8, 4}, 2, "qlearning", "tuned", 0.5, 1.0),
      record("forest8", {16, 8, 4}, 1, "oracle", "best", 0.8, 1.0, true),
      record("forest8", {16, 8, 4}, 2, "oracle", "best", 0.6, 1.0, true),
  };
  records[0].metrics.reward = 9.9;
  records[1].metrics.reward = 20;
  records[2].metrics.reward = 9;
  records[3].metrics.reward = 19;
  for (ResultRecord& r : records)
    r.best_return = r.id.seed == 1 ? BestReturn{10, 0.7, true} : BestReturn{20, 0.5, false};
  const Table4 t = make_table4(records, registry_);
  ASSERT_EQ(t.rows.size(), 2u);
  ASSERT_TRUE(t.rows[0].optima);
  const OptimaColumns& q = *t.rows[0].optima;
  EXPECT_EQ(q.fields, 2);
  EXPECT_EQ(q.exact, 1);
  EXPECT_DOUBLE_EQ(*q.energy_of_oracle, 1.25 / 1.4);
  EXPECT_DOUBLE_EQ(q.energy_of_best_return, 1.25 / 1.2);
  EXPECT_DOUBLE_EQ(q.return_of_best_return, 29.9 / 30);
  EXPECT_DOUBLE_EQ(*q.worst_return_of_best_return, 0.99);
  EXPECT_EQ(q.worst_seed, 1u);
  EXPECT_DOUBLE_EQ(*t.rows[1].optima->energy_of_oracle, 1.0);
  EXPECT_DOUBLE_EQ(t.rows[1].optima->return_of_best_return, 28.0 / 30);
  const std::string md = table4_markdown(t);
  EXPECT_NE(md.find("| Forest 8 (8x8) | 16, 8, 4 | qlearning | tuned | 2 | 0.8929 | 1.0417 | 0.9967 | 0.9900 (seed 1) "
                    "| 1 of 2 |\n"),
            std::string::npos)
      << md;
  EXPECT_NE(table4_csv(t).find(",2,1,1.0416666666666667,0.9966666666666666,0.99,1\n"), std::string::npos)
      << table4_csv(t);
  // Lines from before the best return: no such section.
  for (ResultRecord& r : records) r.best_return.reset();
  EXPECT_EQ(table4_markdown(make_table4(records, registry_)).find("Against both optima"), std::string::npos);
}

TEST_F(Table, FrontShareAndMeanHypervolumeRatioPerRow) {
  std::vector<ResultRecord> records;
  // Three seeds of qlearning: on the front with ratio 1, dominated at 0.5, dominated spanning
  // nothing (no HR visit: 0); one of the oracle, on it, on a front that spans no volume.
  for (const auto& [seed, on, ratio] : {std::tuple{1, true, 1.0}, {2, false, 0.5}, {3, false, 0.0}}) {
    records.push_back(record("forest8", {4, 2, 0}, seed, "qlearning", "tuned", 0.8, 1.0));
    records.back().front = FrontPlace{on, ratio};
  }
  records.push_back(record("forest8", {4, 2, 0}, 1, "oracle", "best", 0.9, 1.0, true));
  records.back().front = FrontPlace{true, std::nullopt};
  // A row where one seed's field had no front (too many PoIs) has no front columns.
  records.push_back(record("forest10", {32, 16, 8}, 1, "qlearning", "tuned", 0.5, 0.5));
  records.push_back(record("forest10", {32, 16, 8}, 2, "qlearning", "tuned", 0.5, 0.5));
  records.back().front = FrontPlace{true, 1.0};
  const Table4 t = make_table4(records, registry_);
  ASSERT_EQ(t.rows.size(), 3u);
  ASSERT_TRUE(t.rows[0].front);
  EXPECT_EQ(t.rows[0].front->on_front, 1);
  EXPECT_EQ(t.rows[0].front->flights, 3);
  EXPECT_DOUBLE_EQ(t.rows[0].front->hypervolume_ratio.mean, 0.5);
  EXPECT_DOUBLE_EQ(t.rows[0].front->hypervolume_ratio.std, 0.5);
  EXPECT_EQ(t.rows[1].front->ratio_flights, 0);
  EXPECT_FALSE(t.rows[2].front);
  const std::string md = front_markdown(t);
  EXPECT_NE(md.find("| Forest 8 (8x8) | 4, 2, 0 | qlearning | tuned | 3 | 33 % | 0.500 ± 0.500 |\n"), std::string::npos)
      << md;
  EXPECT_NE(md.find("|  |  | oracle | best | 1 | 100 % |  |\n"), std::string::npos) << md;
  EXPECT_EQ(md.find("32, 16, 8"), std::string::npos) << md;
  EXPECT_EQ(front_markdown(make_table4(std::vector<ResultRecord>(records.end() - 2, records.end()), registry_)), "");
}

TEST(PaperTable4, EveryRowOfThePaper) {
  EXPECT_EQ(paper_table4("forest12", {64, 32, 16})->energy, 0.03);
  EXPECT_EQ(paper_table4("forest10", {8, 4, 0})->coverage, 0.98);
  EXPECT_EQ(paper_table4("forest8", {16, 8, 4})->safety, 1.00);
  int rows = 0;
  for (const Preset& p : presets())
    for (const Configuration& c : p.configurations) rows += paper_table4(p.name, c).has_value();
  EXPECT_EQ(rows, 9);
  EXPECT_FALSE(paper_table4("forest8", {5, 2, 0}));
}

}  // namespace
}  // namespace farlab::experiment
