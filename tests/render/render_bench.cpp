// Timings of the renderer (issue 5): the whole farlab-headless render process for a 12x12
// field at 1024x1024 (target under 150 ms), the frames per second of the whole video process
// at 720x720 (target at least 60), and the parts: one frame drawn and read back, PNG encoding.
//   build/tests/render_bench [--benchmark_filter=REGEX]
#include <benchmark/benchmark.h>
#include <spawn.h>
#include <sys/wait.h>

#include <chrono>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "planners/registry.h"
#include "render/offscreen_renderer.h"
#include "render/png_file.h"
#include "render/scene_figure.h"
#include "sim/generation.h"
#include "sim/trajectory_file.h"

extern char** environ;

namespace farlab {

namespace fs = std::filesystem;

// The Done-when field: forest12 with 16 PoIs, seed 3, flown by the oracle.
struct Fixture {
  fs::path dir;
  Scenario scenario;
  std::vector<Action> actions;
  fs::path trajectory;

  Fixture() {
    dir = fs::temp_directory_path() / ("farlab-render-bench-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    scenario = generate_preset_scenario(*find_preset("forest12"), {16, 8, 0}, 3);
    PlannerRegistry registry;
    register_builtin_planners(registry);
    const auto planner = registry.make("oracle", std::make_shared<const Field>(scenario), 1);
    planner->train({}, {}, {});
    actions = greedy_actions(*planner);
    trajectory = dir / "trajectory.json";
    write_trajectory_file(trajectory, make_trajectory(Field(scenario), "oracle", replay(Field(scenario), actions)));
  }
  ~Fixture() { fs::remove_all(dir); }
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

// Runs farlab-headless with `args` and returns its wall time in seconds, or -1 on failure.
double run_headless(std::vector<std::string> args) {
  args.insert(args.begin(), FARLAB_HEADLESS);
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const auto start = std::chrono::steady_clock::now();
  pid_t pid = -1;
  if (posix_spawn(&pid, FARLAB_HEADLESS, nullptr, nullptr, argv.data(), environ) != 0) return -1;
  int status = 0;
  waitpid(pid, &status, 0);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return WIFEXITED(status) && WEXITSTATUS(status) == 0 ? seconds : -1;
}

void render_process(benchmark::State& state) {
  const Fixture& f = fixture();
  const std::string out = (f.dir / "figure.png").string();
  for (auto _ : state) {
    const double s = run_headless({"render", "--trajectory", f.trajectory.string(), "-o", out});
    if (s < 0) return state.SkipWithError("farlab-headless render failed");
    state.SetIterationTime(s);
  }
  state.counters["bytes"] = static_cast<double>(fs::file_size(out));
}

void video_process(benchmark::State& state, const char* name) {
  const Fixture& f = fixture();
  const std::string out = (f.dir / name).string();
  const double frames = static_cast<double>(f.actions.size() + 1);
  double total = 0;
  for (auto _ : state) {
    const double s = run_headless({"video", "--trajectory", f.trajectory.string(), "-o", out});
    if (s < 0) return state.SkipWithError("farlab-headless video failed (is ffmpeg installed?)");
    state.SetIterationTime(s);
    total += s;
  }
  state.counters["frames"] = frames;
  state.counters["frames/s"] = frames * static_cast<double>(state.iterations()) / total;
}

// One video frame drawn and read back, the renderer kept (as the video command keeps it).
void frame_in_process(benchmark::State& state) {
  const Fixture& f = fixture();
  const Field field(f.scenario);
  const EpisodeRecord episode = replay(field, f.actions);
  const int side = static_cast<int>(state.range(0));
  render::OffscreenRenderer renderer(side, side);
  int step = 0;
  int triangles = 0;
  for (auto _ : state) {
    const render::SceneFigure figure = render::episode_frame(field, episode, "oracle", step);
    const render::Image& image = renderer.render([&](ImDrawList* dl, ImVec2 size, const render::Fonts& fonts) {
      render::draw_scene_figure(dl, ImVec2(0, 0), size, figure, fonts, false);  // cleared to paper
      triangles = dl->IdxBuffer.Size / 3;
    });
    benchmark::DoNotOptimize(image.rgba.data());
    step = (step + 1) % static_cast<int>(f.actions.size() + 1);
  }
  state.counters["triangles"] = triangles;
}

// The fixed cost of a frame: clearing, an empty draw list, reading back.
void empty_frame(benchmark::State& state) {
  const int side = static_cast<int>(state.range(0));
  render::OffscreenRenderer renderer(side, side);
  for (auto _ : state) {
    const render::Image& image = renderer.render([](ImDrawList*, ImVec2, const render::Fonts&) {});
    benchmark::DoNotOptimize(image.rgba.data());
  }
}

void png_encoding(benchmark::State& state) {
  const Fixture& f = fixture();
  const Field field(f.scenario);
  render::OffscreenRenderer renderer(1024, 1024);
  const render::SceneFigure figure = render::episode_figure(field, replay(field, f.actions), "oracle");
  const render::Image image = renderer.render([&](ImDrawList* dl, ImVec2 size, const render::Fonts& fonts) {
    render::draw_scene_figure(dl, ImVec2(0, 0), size, figure, fonts, false);  // cleared to paper
  });
  std::size_t bytes = 0;
  for (auto _ : state) bytes = render::encode_png(image).size();
  state.counters["bytes"] = static_cast<double>(bytes);
}

void startup(benchmark::State& state) {
  for (auto _ : state) {
    render::OffscreenRenderer renderer(1024, 1024);
    benchmark::DoNotOptimize(renderer.fonts().size[0]);
  }
}

}  // namespace farlab

int main(int argc, char** argv) {
  using namespace farlab;
  benchmark::RegisterBenchmark("render_process/forest12/1024", render_process)
      ->UseManualTime()
      ->Unit(benchmark::kMillisecond)
      ->Iterations(20);
  benchmark::RegisterBenchmark("video_process/mp4/720", video_process, "v.mp4")
      ->UseManualTime()
      ->Unit(benchmark::kMillisecond)
      ->Iterations(5);
  benchmark::RegisterBenchmark("video_process/gif/720", video_process, "v.gif")
      ->UseManualTime()
      ->Unit(benchmark::kMillisecond)
      ->Iterations(3);
  benchmark::RegisterBenchmark("frame", frame_in_process)->Arg(720)->Arg(1024)->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("empty_frame", empty_frame)->Arg(720)->Arg(1024)->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("png_encode/1024", png_encoding)->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("offscreen_renderer_startup/1024", startup)
      ->Unit(benchmark::kMillisecond)
      ->Iterations(10);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
