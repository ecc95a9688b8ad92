#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>

#include "planners/registry.h"
#include "render/legend.h"
#include "render/offscreen_renderer.h"
#include "render/palette.h"
#include "render/scene_figure.h"
#include "render/video_file.h"
#include "sim/fire_chances.h"
#include "sim/forecast.h"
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
    write_trajectory_file(path("t.json"), make_trajectory(field, "oracle", replay(field, actions_)));
    std::ofstream(path("curves.csv")) << "episode,steps,collisions,reward,visited,epsilon\n"
                                         "1,40,3,-1,1,1\n2,30,1,2,3,0.9\n3,20,0,4,5,0.8\n";
    std::ofstream(path("results.jsonl"))
        << R"({"preset":"forest8","pois":8,"fires":4,"obstacles":2,"seed":0,"planner":"oracle","coverage":1,"safety":1,"energy":0.8})"
        << "\n";
    inputs_ = count_files();
  }

  testing::ProgramResult run(const std::string& args, const std::string& env = "") {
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
    const testing::ProgramResult r = run(args);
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

// A 5x4 field with room to fly before the one PoI: base (0, 0), fire (2, 1), PoI (4, 3).
Scenario tiny_scenario() {
  Scenario s;
  s.name = "tiny";
  s.width = 5;
  s.height = 4;
  s.fires = {{2, 1}};
  s.pois = {{4, 3}};
  return s;
}

// render --overlay with a planner that train --save-planner wrote.
class RenderOverlayCli : public RenderCli {
 protected:
  void SetUp() override {
    RenderCli::SetUp();
    write_scenario_file(path("tiny.json"), tiny_scenario());
    const testing::ProgramResult r =
        run("train --scenario " + path("tiny.json") +
            " --planner qlearning --episodes 300 --seed 1 --save-planner --out " + path("run"));
    ASSERT_EQ(r.status, 0) << r.err;
    inputs_ = count_files();
  }

  // The saved planner, loaded here as render loads it, and what it offers at the start.
  CellOverlay start_inspection(const Field& field) const {
    PlannerRegistry registry;
    register_builtin_planners(registry);
    std::ifstream in(path("run/planner.json"));
    const nlohmann::json saved = nlohmann::json::parse(in);
    auto planner = registry.make("qlearning", std::make_shared<const Field>(field), 0);
    planner->load(saved.at("state"));
    return planner->inspect(start_episode(field));
  }

  // Where the field is in a w x h picture of `figure`.
  static render::FieldView field_view(const render::SceneFigure& figure, int w, int h) {
    render::OffscreenRenderer renderer(w, h);
    return render::layout_scene_figure(ImVec2(0, 0), ImVec2(w, h), figure, renderer.fonts()).field;
  }

  static std::uint32_t at(const render::Image& image, const render::FieldView& v, Cell c, float fx, float fy) {
    const ImVec2 p = v.at(c, fx, fy);
    return image.rgb(static_cast<int>(p.x), static_cast<int>(p.y));
  }

  // The figure render draws for the scenario alone with an overlay.
  static render::SceneFigure overlay_figure(const Field& field, CellOverlay overlay) {
    render::SceneFigure figure = render::episode_figure(field, {}, "");
    figure.scene.overlay = std::move(overlay);
    figure.legend = render::scene_legend(figure.scene);
    return figure;
  }

  // A free cell without a PoI where `pick` is true, its centre clear of everything but the overlay.
  template <typename Pick>
  static std::optional<Cell> plain_cell(const Field& field, Pick pick) {
    for (int i = 0; i < field.cell_count(); ++i)
      if (field.kind(i) == CellKind::Free && field.poi_at(i) < 0 && pick(i)) return field.cell(i);
    return std::nullopt;
  }
};

TEST_F(RenderOverlayCli, PolicyOverlayDrawsTheGreedyArrows) {
  const Field field(tiny_scenario());
  const CellOverlay seen = start_inspection(field);
  const std::optional<Cell> cell = plain_cell(field, [&](int i) {
    return seen.greedy[i] && *seen.greedy[i] != Action::Land;  // an arrow runs through the centre
  });
  ASSERT_TRUE(cell) << "the planner has no greedy move on a free cell at the start";

  auto r = run("render --scenario " + path("tiny.json") + " --width 600 --height 600 -o " + path("plain.png"));
  ASSERT_EQ(r.status, 0) << r.err;
  r = run("render --scenario " + path("tiny.json") + " --overlay policy --planner-state " + path("run/planner.json") +
          " --width 600 --height 600 -o " + path("policy.png"));
  ASSERT_EQ(r.status, 0) << r.err;

  const render::Image plain = testing::load_png(path("plain.png")), policy = testing::load_png(path("policy.png"));
  ASSERT_EQ(policy.width, 600);
  const render::FieldView plain_view = field_view(render::episode_figure(field, {}, ""), 600, 600);
  const render::FieldView policy_view = field_view(overlay_figure(field, {seen.greedy, {}}), 600, 600);
  EXPECT_TRUE(testing::near_color(at(plain, plain_view, *cell, 0.5f, 0.5f), render::palette::kPaper));
  EXPECT_TRUE(testing::near_color(at(policy, policy_view, *cell, 0.5f, 0.5f), render::palette::kArrow, 8))
      << std::hex << at(policy, policy_view, *cell, 0.5f, 0.5f);
}

TEST_F(RenderOverlayCli, ValueOverlayDrawsTheValueHeat) {
  const Field field(tiny_scenario());
  const CellOverlay seen = start_inspection(field);
  const auto range = render::value_range({{}, seen.value});
  ASSERT_TRUE(range);
  int best = -1;
  for (int i = 0; i < field.cell_count(); ++i)
    if (field.kind(i) == CellKind::Free && field.poi_at(i) < 0 && std::isfinite(seen.value[i]) &&
        (best < 0 || seen.value[i] > seen.value[best]))
      best = i;
  ASSERT_GE(best, 0);
  const float t = static_cast<float>((seen.value[best] - range->first) / (range->second - range->first));
  ASSERT_GT(t, 0.3f) << "too pale to tell from paper";

  const auto r = run("render --scenario " + path("tiny.json") + " --overlay value --planner-state " +
                     path("run/planner.json") + " --width 600 --height 600 -o " + path("value.png"));
  ASSERT_EQ(r.status, 0) << r.err;
  const render::Image value = testing::load_png(path("value.png"));
  const render::FieldView view = field_view(overlay_figure(field, {{}, seen.value}), 600, 600);
  EXPECT_TRUE(testing::near_color(at(value, view, field.cell(best), 0.2f, 0.2f),
                                  render::mix(render::palette::kValueLow, render::palette::kValueHigh, t), 3));
}

TEST_F(RenderOverlayCli, StepPicksTheStateOfATrajectory) {
  const std::string args = "render --trajectory " + path("run/trajectory.json") + " --overlay policy --planner-state " +
                           path("run/planner.json");
  const auto r = run(args + " --step 1 -o " + path("step.png"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(testing::load_png(path("step.png")).width, 1024);
  fs::remove(path("step.png"));
  expect_refused(args + " --step 100000 -o " + path("o.png"), "steps");
  expect_refused("render --scenario " + path("tiny.json") + " --overlay policy --planner-state " +
                     path("run/planner.json") + " --step 1 -o " + path("o.png"),
                 "give --trajectory FILE");
  // --step alone draws the episode as it stands after that step.
  ASSERT_EQ(run("render --trajectory " + path("run/trajectory.json") + " --step 1 -o " + path("alone.png")).status, 0);
  fs::remove(path("alone.png"));
  expect_refused("render --scenario " + path("tiny.json") + " --overlay arrival -o " + path("o.png"), "no dynamics");
}

TEST_F(RenderOverlayCli, OverlayRefusesAMissingOrUnfitPlanner) {
  const std::string tiny = "render --scenario " + path("tiny.json");
  expect_refused(tiny + " --overlay policy -o " + path("o.png"), "needs --planner-state FILE");
  expect_refused(tiny + " --planner-state " + path("run/planner.json") + " -o " + path("o.png"), "give --overlay");
  expect_refused(tiny + " --overlay policy --planner-state " + path("none.json") + " -o " + path("o.png"), "none.json");
  // A planner of the 8x8 field flies cells the 5x4 one does not have.
  auto r = run("train --scenario " + path("f.json") + " --episodes 50 --save-planner --out " + path("run8"));
  ASSERT_EQ(r.status, 0) << r.err;
  ++inputs_;
  expect_refused(tiny + " --overlay value --planner-state " + path("run8/planner.json") + " -o " + path("o.png"),
                 path("run8/planner.json") + ": trained on scenario forest8-8-4-2-s3, not on tiny");
  // The oracle knows routes, not values.
  r = run("train --scenario " + path("tiny.json") + " --planner oracle --save-planner --out " + path("oracle"));
  ASSERT_EQ(r.status, 0) << r.err;
  ++inputs_;
  expect_refused(tiny + " --overlay value --planner-state " + path("oracle/planner.json") + " -o " + path("o.png"),
                 "the oracle planner of " + path("oracle/planner.json") + " has nothing to draw");
  // The same scenario name with a cell changed since the planner was trained.
  {
    std::ifstream in(path("tiny.json"));
    nlohmann::json changed = nlohmann::json::parse(in);
    changed["obstacles"].push_back({4, 0});
    std::ofstream(path("tiny-changed.json")) << changed.dump();
    ++inputs_;
  }
  expect_refused("render --scenario " + path("tiny-changed.json") + " --overlay policy --planner-state " +
                     path("run/planner.json") + " -o " + path("o.png"),
                 "trained on another version of scenario tiny");
  std::ifstream trained(path("run/planner.json"));
  const nlohmann::json scenario = nlohmann::json::parse(trained).at("scenario");
  const auto planner_file = [&](const std::string& planner, const std::string& state) {
    return R"({"format": "farlab-planner/1", "planner": )" + planner + R"(, "preset": "tuned", "scenario": )" +
           scenario.dump() + R"(, "state": )" + state + "}";
  };
  const std::pair<std::string, std::string> malformed[] = {
      {"{", "p0.json"},
      {R"({"planner": "qlearning"})", "p1.json: format: is missing"},
      {planner_file("3", "{}"), "p2.json: planner: "},
      {planner_file(R"("qlearning")", "{}"), "p3.json: qlearning: not a saved qlearning planner"},
      {planner_file(R"("nope")", "{}"), "unknown planner 'nope'"},
  };
  for (std::size_t i = 0; i < std::size(malformed); ++i) {
    const std::string file = path("p" + std::to_string(i) + ".json");
    std::ofstream(file) << malformed[i].first;
    ++inputs_;
    expect_refused(tiny + " --overlay policy --planner-state " + file + " -o " + path("o.png"), malformed[i].second);
  }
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

TEST_F(RenderCli, AVideosFrameKIsRenderStepKOnASpreadingFire) {
  ASSERT_EQ(run("generate --preset forest8 --pois 8 --seed 3 --every 2 --p-burn 0.6 --wind-to SE --wind-speed 5 -o " +
                path("fire.json"))
                .status,
            0);
  ASSERT_EQ(run("train --scenario " + path("fire.json") + " --planner oracle --out " + path("run")).status, 0);
  const std::string flight = path("run/trajectory.json");
  ASSERT_EQ(run("video --trajectory " + flight + " --width 240 --height 200 -o " + path("frames/")).status, 0);
  const int steps = static_cast<int>(read_trajectory_file(flight).actions.size());
  for (const int k : {0, steps / 2, steps}) {
    const std::string still = path("step" + std::to_string(k) + ".png");
    ASSERT_EQ(run("render --trajectory " + flight + " --step " + std::to_string(k) + " --width 240 --height 200 -o " +
                  still)
                  .status,
              0);
    char frame[32];
    std::snprintf(frame, sizeof frame, "frames/frame-%06d.png", k);
    EXPECT_EQ(testing::load_png(path(frame)).rgba, testing::load_png(still).rgba) << "step " << k;
  }
}

// render --overlay forecast draws the forecast of the state it draws, --step's, with the flags of
// farlab-headless forecast: the very picture of that forecast's chances on the frame.
TEST_F(RenderCli, ForecastOverlayDrawsTheForecastOfTheStepShown) {
  ASSERT_EQ(run("generate --preset forest8 --pois 8 --seed 3 --every 2 --p-burn 0.6 --wind-to SE --wind-speed 5 -o " +
                path("fire.json"))
                .status,
            0);
  // A flight by hand: out and back over the field, ten steps.
  const Field drawn(read_scenario_file(path("fire.json")));
  using A = Action;
  const std::vector<Action> hand = {A::East,  A::East,  A::South, A::South, A::East,
                                    A::North, A::West,  A::West,  A::North, A::West};
  write_trajectory_file(path("hand.json"), make_trajectory(drawn, "hand", replay(drawn, hand)));
  inputs_ = count_files();
  const std::string flight = path("hand.json");
  const auto r = run("render --trajectory " + flight +
                     " --step 6 --overlay forecast --members 200 --ticks 4 --seed 9 --width 500 --height 520 -o " +
                     path("forecast.png"));
  ASSERT_EQ(r.status, 0) << r.err;

  const Trajectory t = read_trajectory_file(flight);
  const Field field(t.scenario);
  const EpisodeRecord episode = replay(field, t.actions);
  render::SceneFigure figure = render::episode_frame(field, episode, t.planner, 6);
  figure.scene.forecast = fire_chances(forecast_fire(Present(field, episode.states[6]), {200, 4, 9}));
  figure.legend = render::scene_legend(figure.scene);
  render::OffscreenRenderer renderer(500, 520);
  EXPECT_EQ(testing::load_png(path("forecast.png")).rgba, render::render_scene_figure(renderer, figure).rgba);
  const auto& burning = figure.scene.forecast->burning;
  EXPECT_TRUE(std::any_of(burning.begin(), burning.end(), [](double p) { return p > 0 && p < 1; }))
      << "a forecast with no doubt in it tests little";
  fs::remove(path("forecast.png"));

  const std::string args = "render --trajectory " + flight + " --step 6 ";
  expect_refused(args + "--members 10 -o " + path("o.png"), "--overlay forecast: add it or drop them");
  expect_refused(args + "--overlay policy --seed 3 -o " + path("o.png"), "--overlay forecast: add it or drop them");
  expect_refused(args + "--overlay forecast --planner-state " + path("hand.json") + " -o " + path("o.png"),
                 "--overlay forecast draws the fire, not a planner");
  expect_refused("render --scenario " + path("f.json") + " --overlay forecast -o " + path("o.png"), "no dynamics");
  expect_refused(args + "--overlay forecast --members 0 -o " + path("o.png"), "--members");
}

TEST_F(RenderCli, VideoRefusesBadUsageAndSaysWhenFfmpegIsMissing) {
  expect_refused("video --trajectory " + path("t.json") + " -o " + path("v.avi"), "OUT.mp4, OUT.gif or a folder");
  expect_refused("video --trajectory " + path("t.json") + " --fps 0 -o " + path("v.mp4"), "--fps");
  expect_refused("video --trajectory " + path("f.json") + " -o " + path("v.mp4"), "f.json");
  expect_refused("video -o " + path("v.mp4"), "--trajectory");
  fs::create_directories(path("empty-bin"));
  ++inputs_;
  const testing::ProgramResult r =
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
