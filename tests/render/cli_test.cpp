#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "render/video_file.h"
#include "sim/generation.h"
#include "sim/scenario_file.h"
#include "sim/trajectory_file.h"
#include "tests/render/render_test_support.h"

namespace farlab {
namespace {

namespace fs = std::filesystem;

// farlab-headless render, video and plot, run as a user runs them.
class RenderCli : public testing::TempFolderTest {
 protected:
  void SetUp() override {
    TempFolderTest::SetUp();
    scenario_ = generate_preset_scenario(*find_preset("forest8"), {8, 4, 2}, 3);
    write_scenario_file(path("f.json"), scenario_);
    const Field field(scenario_);
    actions_ = testing::oracle_actions(scenario_);
    write_trajectory_file(path("t.json"), make_trajectory(field, "oracle", actions_));
    std::ofstream(path("curves.csv")) << "episode,steps,collisions,reward,visited,epsilon\n"
                                         "1,40,3,-1,1,1\n2,30,1,2,3,0.9\n3,20,0,4,5,0.8\n";
    std::ofstream(path("results.jsonl"))
        << R"({"preset":"forest8","pois":8,"fires":4,"obstacles":2,"seed":0,"planner":"oracle","coverage":1,"safety":1,"energy":0.8})"
        << "\n";
    inputs_ = count_files();
  }

  testing::Run run(const std::string& args, const std::string& env = "") {
    return testing::run_command(env + std::string(FARLAB_HEADLESS) + " " + args, path("stderr"));
  }
  std::size_t count_files() const {
    std::size_t n = 0;
    for (const auto& e : fs::directory_iterator(dir_)) n += e.path().filename() != "stderr";
    return n;
  }
  // Lines the program wrote on stderr (a sanitizer build adds its own report after them).
  static long program_lines(const std::string& err) {
    long n = 0;
    std::istringstream in(err);
    for (std::string line; std::getline(in, line);) n += line.starts_with("farlab-headless:");
    return n;
  }
  // Bad usage or input: exit 2, one line on stderr, nothing written.
  void expect_refused(const std::string& args, const std::string& says) {
    const testing::Run r = run(args);
    EXPECT_EQ(r.status, 2) << args << ": " << r.err;
    EXPECT_EQ(program_lines(r.err), 1) << args << ": " << r.err;
    EXPECT_NE(r.err.find(says), std::string::npos) << args << ": " << r.err;
    EXPECT_EQ(count_files(), inputs_) << args;
  }

  Scenario scenario_;
  std::vector<Action> actions_;
  std::size_t inputs_ = 0;
};

TEST_F(RenderCli, RendersAScenarioAndATrajectory) {
  auto r = run("render --scenario " + path("f.json") + " -o " + path("scene.png"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(testing::load_png(path("scene.png")).width, 1024);
  r = run("render --trajectory " + path("t.json") + " --width 640 --height 480 -o " + path("t.png"));
  ASSERT_EQ(r.status, 0) << r.err;
  const render::Image image = testing::load_png(path("t.png"));
  EXPECT_EQ(image.width, 640);
  EXPECT_EQ(image.height, 480);
  r = run("render --scenario " + path("f.json") + " --trajectory " + path("t.json") + " -o " + path("both.png"));
  EXPECT_EQ(r.status, 0) << r.err;
}

TEST_F(RenderCli, RenderFallsBackToImGuisFontWithAWarning) {
  const auto r = run("render --scenario " + path("f.json") + " -o " + path("scene.png"),
                     "env FARLAB_FONT_DIR=" + path("no-fonts") + " ");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("warning: cannot read"), std::string::npos) << r.err;
  EXPECT_EQ(program_lines(r.err), 1) << r.err;
  EXPECT_EQ(testing::load_png(path("scene.png")).width, 1024);
}

TEST_F(RenderCli, RenderRefusesBadUsageAndInput) {
  expect_refused("render --scenario " + path("f.json") + " --overlay policy -o " + path("o.png"),
                 "needs a trained planner (see train)");
  expect_refused("render --scenario " + path("f.json") + " --overlay heat -o " + path("o.png"), "--overlay");
  expect_refused("render -o " + path("o.png"), "give --scenario FILE or --trajectory FILE");
  expect_refused("render --scenario " + path("f.json") + " -o " + path("o.jpg"), "*.png");
  expect_refused("render --scenario " + path("f.json") + " -o " + path("no/such/o.png"), "does not exist");
  expect_refused("render --scenario " + path("missing.json") + " -o " + path("o.png"), "missing.json");
  expect_refused("render --scenario " + path("f.json") + " --width 10 -o " + path("o.png"), "--width");
  std::ofstream(path("bad.json")) << R"({"format":"farlab-scenario/1","name":"x","width":"8"})";
  ++inputs_;
  expect_refused("render --scenario " + path("bad.json") + " -o " + path("o.png"), "width");
  // A trajectory of another scenario than --scenario says.
  write_scenario_file(path("g.json"), generate_preset_scenario(*find_preset("forest8"), {8, 4, 2}, 4));
  ++inputs_;
  expect_refused("render --scenario " + path("g.json") + " --trajectory " + path("t.json") + " -o " + path("o.png"),
                 "differs from --scenario");
}

TEST_F(RenderCli, VideoWritesOneFramePerStep) {
  auto r = run("video --trajectory " + path("t.json") + " --width 200 --height 160 -o " + path("frames/"));
  ASSERT_EQ(r.status, 0) << r.err;
  std::size_t frames = 0;
  for (const auto& e : fs::directory_iterator(path("frames"))) frames += e.path().extension() == ".png";
  EXPECT_EQ(frames, actions_.size() + 1);
  if (!render::find_program("ffmpeg")) GTEST_SKIP() << "ffmpeg is not installed";
  r = run("video --trajectory " + path("t.json") + " --fps 25 --width 201 --height 161 -o " + path("v.mp4"));
  ASSERT_EQ(r.status, 0) << r.err;
  const int counted = testing::count_frames(path("v.mp4"), path("ffprobe.err"));
  if (counted != -1) {
    EXPECT_EQ(counted, static_cast<int>(actions_.size()) + 1);
  }
}

TEST_F(RenderCli, VideoRefusesBadUsageAndSaysWhenFfmpegIsMissing) {
  expect_refused("video --trajectory " + path("t.json") + " -o " + path("v.avi"), "OUT.mp4, OUT.gif or a folder");
  expect_refused("video --trajectory " + path("t.json") + " --fps 0 -o " + path("v.mp4"), "--fps");
  expect_refused("video --trajectory " + path("f.json") + " -o " + path("v.mp4"), "f.json");
  expect_refused("video -o " + path("v.mp4"), "--trajectory");
  fs::create_directories(path("empty-bin"));
  ++inputs_;
  const testing::Run r =
      run("video --trajectory " + path("t.json") + " -o " + path("v.mp4"), "env PATH=" + path("empty-bin") + " ");
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("ffmpeg not found"), std::string::npos) << r.err;
  EXPECT_EQ(count_files(), inputs_);
}

TEST_F(RenderCli, PlotsCurvesAndResults) {
  auto r = run("plot --curves " + path("curves.csv") + " -o " + path("curves.png"));
  ASSERT_EQ(r.status, 0) << r.err;
  const render::Image curves = testing::load_png(path("curves.png"));
  EXPECT_EQ(curves.width, 1600);
  EXPECT_EQ(curves.height, 1200);
  r = run("plot --results " + path("results.jsonl") + " --width 900 --height 400 -o " + path("results.png"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(testing::load_png(path("results.png")).width, 900);
}

TEST_F(RenderCli, PlotRefusesBadUsageAndInput) {
  expect_refused("plot -o " + path("p.png"), "either --curves FILE or --results FILE");
  expect_refused("plot --curves " + path("curves.csv") + " --results " + path("results.jsonl") + " -o " + path("p.png"),
                 "either --curves FILE or --results FILE");
  expect_refused("plot --curves " + path("results.jsonl") + " -o " + path("p.png"), "no column");
  expect_refused("plot --results " + path("curves.csv") + " -o " + path("p.png"), "not a JSON object");
  expect_refused("plot --curves " + path("nothing.csv") + " -o " + path("p.png"), "nothing.csv");
}

}  // namespace
}  // namespace farlab
