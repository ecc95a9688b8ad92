#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <thread>

#include "tests/headless/run_program.h"

extern char** environ;

namespace farlab {
namespace {

namespace fs = std::filesystem;

// One configuration (forest8, 4 PoIs), qlearning on a small budget and the oracle, four seeds:
// 8 jobs of a tenth of a second or so.
const std::string kTiny =
    "experiment --presets forest8 --pois 4 --planners qlearning,oracle --budget qlearning=20000 --seeds 4";
constexpr std::size_t kTinyJobs = 8;

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::size_t count_lines(const fs::path& p) {
  const std::string t = read_text(p);
  return static_cast<std::size_t>(std::count(t.begin(), t.end(), '\n'));
}

// A PNG's width and height, from its IHDR chunk.
std::pair<int, int> png_size(const fs::path& p) {
  const std::string t = read_text(p);
  if (t.size() < 24 || t.compare(1, 3, "PNG") != 0) return {0, 0};
  const auto be = [&](std::size_t at) {
    int v = 0;
    for (std::size_t i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(t[at + i]);
    return v;
  };
  return {be(16), be(20)};
}

std::vector<std::string> split(const std::string& line, char by) {
  std::vector<std::string> out;
  std::stringstream s(line);
  for (std::string part; std::getline(s, part, by);) out.push_back(part);
  if (!line.empty() && line.back() == by) out.emplace_back();
  return out;
}

class Experiment : public ::testing::Test {
 protected:
  static fs::path root() {
    static const fs::path r = fs::temp_directory_path() / ("farlab-experiment-" + std::to_string(::getpid()));
    return r;
  }
  // The uninterrupted single-process run the other tests compare with, made on first use (ctest
  // runs each test in a process of its own: those that need no reference make none).
  static fs::path reference() {
    static const bool made = [] {
      const auto r = testing::run_headless(kTiny + " --jobs 2 --out " + (root() / "reference").string(),
                                           (root() / "reference.stderr").string());
      EXPECT_EQ(r.status, 0) << r.err;
      return r.status == 0;
    }();
    if (!made) ADD_FAILURE() << "the reference run failed";
    return root() / "reference";
  }

  static void SetUpTestSuite() {
    fs::remove_all(root());
    fs::create_directories(root());
  }
  static void TearDownTestSuite() { fs::remove_all(root()); }

  void SetUp() override {
    dir_ = root() / ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }

  // Starts farlab-headless with `args` without waiting for it, stderr to a file; -1 if it cannot.
  static pid_t start(const std::string& args, const fs::path& stderr_file) {
    const std::string program = FARLAB_HEADLESS;
    std::vector<std::string> words = {program};
    std::istringstream in(args);
    for (std::string w; in >> w;) words.push_back(w);
    std::vector<char*> argv;
    for (std::string& w : words) argv.push_back(w.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t files;
    posix_spawn_file_actions_init(&files);
    posix_spawn_file_actions_addopen(&files, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&files, 2, stderr_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    pid_t pid = 0;
    const int error = posix_spawn(&pid, program.c_str(), &files, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&files);
    return error == 0 ? pid : -1;
  }

  testing::ProgramResult run(const std::string& args) {
    return testing::run_headless(args, (dir_ / "stderr").string());
  }
  fs::path out() const { return dir_ / "out"; }

  // The table, the CSV and the figures of a run equal the reference's, byte for byte.
  void expect_reference_report(const fs::path& folder) {
    EXPECT_EQ(read_text(folder / "table4.md"), read_text(reference() / "table4.md"));
    EXPECT_EQ(read_text(folder / "table4.csv"), read_text(reference() / "table4.csv"));
    EXPECT_EQ(read_text(folder / "fig7.png"), read_text(reference() / "fig7.png"));
  }

  fs::path dir_;
};

TEST_F(Experiment, TinyRunEndToEnd) {
  const fs::path ref = reference();
  // One line per job, each a complete result.
  ASSERT_EQ(count_lines(ref / "results.jsonl"), kTinyJobs);
  std::map<std::string, std::map<std::uint64_t, nlohmann::json>> by_planner;
  std::istringstream lines(read_text(ref / "results.jsonl"));
  for (std::string line; std::getline(lines, line);) {
    const nlohmann::json j = nlohmann::json::parse(line);
    EXPECT_EQ(j["format"], "farlab-result/1");
    EXPECT_EQ(j["preset"], "forest8");
    EXPECT_EQ(j["configuration"], (nlohmann::json{{"pois", 4}, {"fires", 2}, {"obstacles", 0}}));
    EXPECT_EQ(j["scenario"], "forest8-4-2-0-s" + std::to_string(j["seed"].get<int>()));
    for (const char* key : {"program", "planner_preset", "coverage", "safety", "energy", "steps", "collisions",
                            "returned", "reward", "rescue_step", "train_seconds"})
      EXPECT_TRUE(j.contains(key)) << key << " in " << line;
    EXPECT_EQ(j["planner"] == "oracle", j.contains("exact")) << line;
    // No unseen fires, nor a ceiling on them, where the fire does not spread; the flight against
    // the field's exact front instead.
    EXPECT_FALSE(j.contains("unseen") || j.contains("ceiling")) << line;
    EXPECT_TRUE(j["front"]["on_front"].is_boolean()) << line;
    if (j["front"].contains("hypervolume_ratio")) {
      EXPECT_GE(j["front"]["hypervolume_ratio"].get<double>(), 0) << line;
      EXPECT_LE(j["front"]["hypervolume_ratio"].get<double>(), 1) << line;
    }
    if (j["planner"] == "qlearning") {
      EXPECT_EQ(j["episodes_trained"], 20000);
    }
    by_planner[j["planner"]][j["seed"]] = j;
  }
  ASSERT_EQ(by_planner.size(), 2u);
  EXPECT_EQ(by_planner["qlearning"].size(), 4u);
  EXPECT_EQ(by_planner["oracle"].size(), 4u);

  // The CSV's means and deviations are the lines' (recomputed here in seed order).
  const std::vector<std::string> csv = split(read_text(ref / "table4.csv"), '\n');
  ASSERT_EQ(csv.size(), 4u) << read_text(ref / "table4.csv");  // header, qlearning, oracle, and the final ""
  const std::vector<std::string> header = split(csv[0], ',');
  const auto column = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  for (std::size_t row = 1; row <= 2; ++row) {
    const std::vector<std::string> cells = split(csv[row], ',');
    ASSERT_EQ(cells.size(), header.size()) << csv[row];
    const std::string planner = cells[column("planner")];
    EXPECT_EQ(planner, row == 1 ? "qlearning" : "oracle");
    EXPECT_EQ(cells[column("seeds")], "4");
    for (const std::string metric : {"energy", "safety", "coverage"}) {
      std::vector<double> v;
      for (const auto& [seed, j] : by_planner[planner]) v.push_back(j[metric].get<double>());
      double mean = 0;
      for (double x : v) mean += x;
      mean /= static_cast<double>(v.size());
      double squares = 0;
      for (double x : v) squares += (x - mean) * (x - mean);
      EXPECT_DOUBLE_EQ(std::stod(cells[column(metric + "_mean")]), mean) << planner << " " << metric;
      EXPECT_NEAR(std::stod(cells[column(metric + "_std")]), std::sqrt(squares / 3), 1e-12) << planner << " " << metric;
    }
    EXPECT_EQ(cells[column("paper_energy")], planner == "qlearning" ? "0.86" : "");
    EXPECT_EQ(cells[column("paper_coverage")], planner == "qlearning" ? "1" : "");
  }
  const std::string md = read_text(ref / "table4.md");
  EXPECT_NE(md.find("| Forest 8 (8x8) | 4, 2, 0 | qlearning | tuned | 4 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 0.86 | 1.00 | 1.00 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| oracle | best | 4 |"), std::string::npos) << md;
  EXPECT_NE(md.find("ceiling; exact 4 of 4"), std::string::npos) << md;

  const std::string front = read_text(ref / "front.md");
  EXPECT_NE(front.find("| Forest 8 (8x8) | 4, 2, 0 | qlearning | tuned | 4 |"), std::string::npos) << front;

  // Figure 7 only: there is no forest10 or forest12 in this experiment.
  EXPECT_EQ(png_size(ref / "fig7.png"), std::make_pair(1800, 740));
  EXPECT_FALSE(fs::exists(ref / "fig8.png"));
  EXPECT_FALSE(fs::exists(ref / "fig9.png"));

  const nlohmann::json m = nlohmann::json::parse(read_text(ref / "manifest.json"));
  EXPECT_EQ(m["format"], "farlab-experiment/1");
  EXPECT_NE(m["command_line"].get<std::string>().find("--budget qlearning=20000"), std::string::npos);
  EXPECT_EQ(m["seeds"]["first"], 1);
  EXPECT_EQ(m["seeds"]["last"], 4);
  EXPECT_EQ(m["planners"][0]["planner"], "qlearning");
  EXPECT_EQ(m["planners"][0]["budget"]["episodes"], 20000);
  EXPECT_EQ(m["planners"][0]["parameters"]["discount"], 0.999);
  EXPECT_EQ(m["planners"][1]["parameters"]["exact_limit"], 20);
  EXPECT_EQ(m["jobs"]["planned"], kTinyJobs);
  EXPECT_EQ(m["machine"]["worker_threads"], 2);
  EXPECT_FALSE(m["machine"]["hostname"].get<std::string>().empty());
  EXPECT_GT(m["wall_seconds"].get<double>(), 0);
  EXPECT_EQ(m["running"], false);
}

TEST_F(Experiment, OneWorkerGivesTheSameTableAsTwo) {
  const auto r = run(kTiny + " --jobs 1 --out " + out().string());
  ASSERT_EQ(r.status, 0) << r.err;
  expect_reference_report(out());
}

TEST_F(Experiment, KilledThenResumedGivesTheSameTable) {
  const pid_t pid = start(kTiny + " --jobs 1 --out " + out().string(), dir_ / "killed.stderr");
  ASSERT_GT(pid, 0);
  // Kill it (SIGKILL: no chance to clean up) as soon as its first job is in the file.
  const fs::path results = out() / "results.jsonl";
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (std::chrono::steady_clock::now() < deadline && !(fs::exists(results) && count_lines(results) >= 1))
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  ASSERT_EQ(::kill(pid, SIGKILL), 0);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the experiment ended before it could be killed: "
                                   << read_text(dir_ / "killed.stderr");
  const std::size_t kept = count_lines(results);
  ASSERT_GE(kept, 1u);
  ASSERT_LT(kept, kTinyJobs) << "every job finished before the kill: nothing left to resume";
  EXPECT_FALSE(fs::exists(out() / "table4.md"));

  // Without --resume the folder is refused: its results would be mixed with a new run's.
  const auto refused = run(kTiny + " --jobs 1 --out " + out().string());
  EXPECT_EQ(refused.status, 2);
  EXPECT_NE(refused.err.find("add --resume"), std::string::npos) << refused.err;

  const auto resumed = run(kTiny + " --jobs 1 --resume --out " + out().string());
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  EXPECT_NE(resumed.out.find(std::to_string(kept) + " already in results.jsonl"), std::string::npos) << resumed.out;
  EXPECT_EQ(count_lines(results), kTinyJobs);
  expect_reference_report(out());
  const nlohmann::json m = nlohmann::json::parse(read_text(out() / "manifest.json"));
  ASSERT_EQ(m["sessions"].size(), 2u);
  EXPECT_EQ(m["sessions"][0]["killed"], true);
  EXPECT_EQ(m["jobs"]["in_results_before"], kept);

  // Resuming a finished experiment runs nothing and writes the same report.
  const auto again = run(kTiny + " --jobs 1 --resume --out " + out().string());
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_EQ(count_lines(results), kTinyJobs);
  expect_reference_report(out());
}

// The lines of a results.jsonl, each without its train_seconds (a timing), sorted: two workers
// finish their jobs in either order.
std::vector<std::string> results_lines(const fs::path& file) {
  std::vector<std::string> lines;
  std::istringstream in(read_text(file));
  for (std::string line; std::getline(in, line);) {
    nlohmann::ordered_json j = nlohmann::ordered_json::parse(line);
    j.erase("train_seconds");
    lines.push_back(j.dump());
  }
  std::sort(lines.begin(), lines.end());
  return lines;
}

TEST_F(Experiment, KilledAtRandomMomentsAndResumedGivesTheSameResultsLines) {
  const fs::path results = out() / "results.jsonl";
  const std::string args = kTiny + " --jobs 2 --resume --out " + out().string();
  // Seeded moments: once the file holds one or two more lines (short of the last), after a delay
  // that lands inside a job or a line's write; the last round waits for every line, and so is
  // killed inside the report.
  std::mt19937 random(2017);
  int killed = 0;
  std::string kept;  // the lines in the file after each kill
  constexpr int kRounds = 5;
  for (int round = 0; round < kRounds; ++round) {
    const std::size_t done = fs::exists(results) ? count_lines(results) : 0;
    const std::size_t more = std::uniform_int_distribution<std::size_t>(1, 2)(random);
    const std::size_t lines = round + 1 < kRounds ? std::min(done + more, kTinyJobs - 1) : kTinyJobs;
    const auto delay = std::chrono::milliseconds(std::uniform_int_distribution(0, 150)(random));
    const pid_t pid = start(args, dir_ / ("round" + std::to_string(round) + ".stderr"));
    ASSERT_GT(pid, 0);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
    int status = 0;
    pid_t ended = 0;
    while (std::chrono::steady_clock::now() < deadline && (ended = ::waitpid(pid, &status, WNOHANG)) == 0 &&
           !(fs::exists(results) && count_lines(results) >= lines))
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    if (ended == 0) {
      std::this_thread::sleep_for(delay);
      ::kill(pid, SIGKILL);
      ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    }
    if (WIFSIGNALED(status)) {
      ++killed;
      kept += " " + std::to_string(count_lines(results));
    } else {
      ASSERT_EQ(WEXITSTATUS(status), 0) << read_text(dir_ / ("round" + std::to_string(round) + ".stderr"));
    }
  }
  // Otherwise the runs ended before their kill and the test showed nothing.
  EXPECT_GE(killed, 3) << "lines after each kill:" << kept;
  const auto finished = run(args);
  ASSERT_EQ(finished.status, 0) << finished.err;
  EXPECT_EQ(results_lines(results), results_lines(reference() / "results.jsonl"));
  expect_reference_report(out());
}

TEST_F(Experiment, ACutShortLastLineIsDroppedWithAWarningAndRerun) {
  fs::create_directories(out());
  // The reference's lines but the last, and half of that one, as a kill in mid-write would leave them.
  const std::string all = read_text(reference() / "results.jsonl");
  const std::size_t last = all.rfind('\n', all.size() - 2) + 1;
  {
    std::ofstream f(out() / "results.jsonl", std::ios::binary);
    f << all.substr(0, last) << all.substr(last, (all.size() - last) / 2);
  }
  const auto r = run(kTiny + " --jobs 2 --resume --out " + out().string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("warning: " + (out() / "results.jsonl").string() + ": line 8: cut short"), std::string::npos)
      << r.err;
  EXPECT_NE(r.out.find("7 already in results.jsonl, 1 run now"), std::string::npos) << r.out;
  EXPECT_EQ(count_lines(out() / "results.jsonl"), kTinyJobs);
  // Every line whole again: the broken one was cut away before appending.
  std::istringstream lines(read_text(out() / "results.jsonl"));
  for (std::string line; std::getline(lines, line);) EXPECT_TRUE(nlohmann::json::accept(line)) << line;
  expect_reference_report(out());
}

TEST_F(Experiment, ReportAtAnyTimeReadsWithoutWriting) {
  fs::create_directories(out());
  const std::string all = read_text(reference() / "results.jsonl");
  const std::string partial = all.substr(0, all.size() - 10);  // a line being written
  {
    std::ofstream f(out() / "results.jsonl", std::ios::binary);
    f << partial;
  }
  const auto r = run("experiment --report " + out().string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("line 8: cut short"), std::string::npos) << r.err;
  EXPECT_EQ(read_text(out() / "results.jsonl"), partial);  // another run may be appending: left as it is
  // Seven seeds in all in the table: the line being written is not one of them.
  int seeds = 0;
  const std::vector<std::string> csv = split(read_text(out() / "table4.csv"), '\n');
  for (std::size_t row = 1; row + 1 < csv.size(); ++row) seeds += std::stoi(split(csv[row], ',')[7]);
  EXPECT_EQ(seeds, 7);
  EXPECT_EQ(png_size(out() / "fig7.png"), std::make_pair(1800, 740));

  fs::copy_file(reference() / "results.jsonl", out() / "results.jsonl", fs::copy_options::overwrite_existing);
  ASSERT_EQ(run("experiment --report " + out().string()).status, 0);
  expect_reference_report(out());
}

TEST_F(Experiment, BadUsageExitsTwoWithOneLine) {
  for (const std::string& args : std::vector<std::string>{
           "--out " + out().string(), "--table4", "--presets forest9 --out " + out().string(),
           "--presets forest8 --pois 5 --out " + out().string(),
           "--presets forest8 --planners sarsa --out " + out().string(),
           "--presets forest8 --planners oracle --preset-of qlearning=paper --out " + out().string(),
           "--presets forest8 --planners oracle --budget oracle=ten --out " + out().string(),
           "--presets forest8 --planners oracle --budget qlearning=10 --out " + out().string(),
           "--presets forest8 --seeds 0 --out " + out().string(),
           "--presets forest8 --planners oracle --out " + (dir_ / "stderr/b").string(),
           "--report " + (dir_ / "none").string(), "--report " + out().string() + " --seeds 3",
           "--scenarios " + (dir_ / "none").string() + " --out " + out().string()}) {
    const auto r = run("experiment " + args);
    EXPECT_EQ(r.status, 2) << args << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << ": " << r.err;
  }
  EXPECT_FALSE(fs::exists(out()));
}

TEST_F(Experiment, ScenarioFilesAndSeveralPresetsOfOnePlanner) {
  fs::create_directories(dir_ / "fields");
  for (const char* name : {"b-second", "a-first"}) {
    const auto g = run(std::string("generate --size 5x4 --pois 3 --fires 1 --seed 2 --name ") + name + " -o " +
                       (dir_ / "fields" / (std::string(name) + ".json")).string());
    ASSERT_EQ(g.status, 0) << g.err;
  }
  const auto r =
      run("experiment --scenarios " + (dir_ / "fields").string() +
          " --planners oracle --preset-of oracle=best --preset-of oracle=priority --seeds 2 --jobs 2 --out " +
          out().string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(count_lines(out() / "results.jsonl"), 8u);  // 2 files x 2 seeds x 2 presets
  const std::string md = read_text(out() / "table4.md");
  const std::size_t a = md.find("| a-first.json |"), b = md.find("| b-second.json |");
  EXPECT_NE(a, std::string::npos) << md;
  EXPECT_LT(a, b) << md;
  EXPECT_LT(md.find("| oracle | best |"), md.find("| oracle | priority |")) << md;
  EXPECT_EQ(png_size(out() / "scenarios.png"), std::make_pair(1800, 740));
  const nlohmann::json line = nlohmann::json::parse(split(read_text(out() / "results.jsonl"), '\n')[0]);
  EXPECT_TRUE(line["scenario_file"].get<std::string>().ends_with(".json"));
  EXPECT_FALSE(line.contains("preset"));
}

TEST_F(Experiment, MpiProcessesGiveTheSameTable) {
  const std::string mpiexec = FARLAB_MPIEXEC;
  if (mpiexec.empty()) GTEST_SKIP() << "farlab-headless is built without MPI (configure with -DFARLAB_MPI=ON)";
  if (!fs::exists(mpiexec)) GTEST_SKIP() << mpiexec << " is missing (Debian: apt-get install openmpi-bin)";
  // Two processes on however many cores there are; root needs Open MPI's explicit consent.
  std::string launch = mpiexec + " -np 2 --oversubscribe --bind-to none";
  if (::geteuid() == 0) launch += " --allow-run-as-root";
  const std::string command = launch + " " + FARLAB_HEADLESS + " " + kTiny + " --jobs 1 --out " + out().string() +
                              " >" + (dir_ / "mpi.stdout").string() + " 2>" + (dir_ / "mpi.stderr").string();
  ASSERT_EQ(std::system(command.c_str()), 0) << read_text(dir_ / "mpi.stderr");
  EXPECT_EQ(count_lines(out() / "results.jsonl"), kTinyJobs);
  expect_reference_report(out());
  // Both processes ran jobs: rank 1 asks for one as soon as it starts, and each takes a tenth of a second.
  std::set<int> ranks;
  std::istringstream lines(read_text(out() / "results.jsonl"));
  for (std::string line; std::getline(lines, line);) ranks.insert(nlohmann::json::parse(line)["rank"].get<int>());
  EXPECT_EQ(ranks, (std::set<int>{0, 1}));
  const nlohmann::json m = nlohmann::json::parse(read_text(out() / "manifest.json"));
  EXPECT_EQ(m["machine"]["processes"], 2);
  EXPECT_EQ(m["machine"]["worker_threads"], 2);
}

}  // namespace
}  // namespace farlab
