#include <fmt/format.h>

#include <filesystem>
#include <memory>

#include "headless/command.h"
#include "headless/episode_figure.h"
#include "headless/episode_input.h"
#include "headless/numeric_flags.h"
#include "headless/output_path.h"
#include "render/offscreen_renderer.h"
#include "render/scene_figure.h"
#include "render/video_file.h"

namespace farlab::headless {

namespace {

struct VideoOptions {
  std::string trajectory;
  double fps = 10;
  int width = 720;
  int height = 720;
  std::string output;
};

// The folder a frame folder goes in must exist; the frame folder itself is made.
void check_frame_folder(const std::string& output) {
  namespace fs = std::filesystem;
  fs::path folder(output);
  if (!folder.has_filename()) folder = folder.parent_path();
  const fs::path parent = folder.has_parent_path() ? folder.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(parent, ec))
    throw UsageError(fmt::format("--output {}: folder {} does not exist", output, parent.string()));
}

int run_video(const VideoOptions& o) {
  const auto format = render::video_format_of(o.output);
  if (!format)
    throw UsageError(fmt::format("--output {}: give OUT.mp4, OUT.gif or a folder DIR/ for PNG frames", o.output));
  if (*format == render::VideoFormat::Frames)
    check_frame_folder(o.output);
  else
    check_output_path("--output", o.output);
  const EpisodeInput in = read_episode_input("", o.trajectory);
  const int steps = in.steps();
  render::VideoWriter writer(o.output, *format, o.width, o.height, o.fps);
  render::OffscreenRenderer renderer(o.width, o.height);
  if (!renderer.font_warning().empty()) fmt::print(stderr, "farlab-headless: warning: {}\n", renderer.font_warning());
  // One frame per step: the start, then the state after each action.
  for (int step = 0; step <= steps; ++step) {
    // The picture `render --step` draws of the same step at the same size, by the same call.
    writer.add_frame(render::render_scene_figure(renderer, input_figure(in, step)));
  }
  writer.finish();
  return 0;
}

}  // namespace

void add_video_command(CLI::App& app, CommandRun& run) {
  auto o = std::make_shared<VideoOptions>();
  CLI::App* sub = app.add_subcommand(
      "video", "Play a trajectory as a video, one frame per step: MP4 (H.264) or GIF through ffmpeg, or PNG frames");
  sub->add_option("--trajectory", o->trajectory, "trajectory file (farlab-trajectory/1 or /2)")->required();
  add_number_flag(*sub, "--fps", o->fps, "frames (steps) per second (default 10)", RealRange{0.1, 240});
  constexpr IntegerRange<int> sides{64, 4096};
  add_number_flag(*sub, "--width", o->width, "frame width in pixels (default 720)", sides);
  add_number_flag(*sub, "--height", o->height, "frame height in pixels (default 720)", sides);
  sub->add_option("-o,--output", o->output, "OUT.mp4, OUT.gif, or a folder DIR/ for frame-NNNNNN.png files")
      ->required();
  sub->callback([o, &run] { run = [o] { return run_video(*o); }; });
}

}  // namespace farlab::headless
