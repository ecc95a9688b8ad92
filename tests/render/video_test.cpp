#include <gtest/gtest.h>

#include <fstream>

#include "render/offscreen_renderer.h"
#include "render/scene_figure.h"
#include "render/video_file.h"
#include "sim/generation.h"
#include "tests/render/render_test_support.h"

namespace farlab {
namespace {

namespace fs = std::filesystem;

using namespace render;

class Video : public testing::TempFolderTest {
 protected:
  // Writes the video of a trajectory, one frame per step, as the video command does.
  int write_video(const std::string& output, const Field& field, const std::vector<Action>& actions) {
    const auto format = video_format_of(output);
    EXPECT_TRUE(format.has_value());
    VideoWriter writer(output, *format, 320, 240, 10);
    OffscreenRenderer renderer(320, 240);
    const EpisodeRecord episode = replay(field, actions);
    for (int step = 0; step <= static_cast<int>(actions.size()); ++step) {
      const SceneFigure figure = episode_frame(field, episode, "oracle", step);
      writer.add_frame(renderer.render([&](ImDrawList* dl, ImVec2 size, const Fonts& fonts) {
        draw_scene_figure(dl, ImVec2(0, 0), size, figure, fonts);
      }));
    }
    writer.finish();
    return writer.frames();
  }
};

Scenario small_field() { return generate_preset_scenario(*find_preset("forest8"), {4, 2, 0}, 5); }

TEST_F(Video, FormatFollowsTheOutputName) {
  EXPECT_EQ(video_format_of("a/b.mp4"), VideoFormat::Mp4);
  EXPECT_EQ(video_format_of("b.GIF"), VideoFormat::Gif);
  EXPECT_EQ(video_format_of("frames/"), VideoFormat::Frames);
  EXPECT_EQ(video_format_of(dir_.string()), VideoFormat::Frames);  // an existing folder
  EXPECT_EQ(video_format_of("b.avi"), std::nullopt);
  EXPECT_EQ(video_format_of(""), std::nullopt);
}

TEST_F(Video, FrameFolderHoldsOneFramePerStepAndTheStart) {
  const Field field(small_field());
  const auto actions = testing::oracle_actions(field.scenario());
  ASSERT_GT(actions.size(), 5u);
  EXPECT_EQ(write_video(path("frames/"), field, actions), static_cast<int>(actions.size()) + 1);
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(path("frames"))) files += e.path().extension() == ".png";
  EXPECT_EQ(files, actions.size() + 1);
  const Image first = testing::load_png(path("frames/frame-000000.png"));
  EXPECT_EQ(first.width, 320);
  EXPECT_EQ(first.height, 240);
  // No temporary folder is left beside it.
  for (const auto& e : fs::directory_iterator(dir_)) EXPECT_EQ(e.path().filename().string().front() == '.', false);
  // Writing again into the folder of an earlier video replaces its frames.
  EXPECT_EQ(write_video(path("frames"), field, {actions.begin(), actions.begin() + 3}), 4);
  files = 0;
  for (const auto& e : fs::directory_iterator(path("frames"))) files += e.path().extension() == ".png";
  EXPECT_EQ(files, 4u);
}

TEST_F(Video, FrameFolderWithOtherFilesIsRefused) {
  fs::create_directories(path("mine"));
  std::ofstream(path("mine/notes.txt")) << "keep me";
  EXPECT_THROW(VideoWriter(path("mine/"), VideoFormat::Frames, 64, 64, 10), std::invalid_argument);
  EXPECT_TRUE(fs::exists(path("mine/notes.txt")));
}

TEST_F(Video, Mp4AndGifHaveOneFramePerStepAndTheStart) {
  if (!find_program("ffmpeg")) GTEST_SKIP() << "ffmpeg is not installed";
  const Field field(small_field());
  const auto actions = testing::oracle_actions(field.scenario());
  for (const char* name : {"v.mp4", "v.gif"}) {
    EXPECT_EQ(write_video(path(name), field, actions), static_cast<int>(actions.size()) + 1);
    const int frames = testing::count_frames(path(name), path("ffprobe.err"));
    if (frames == -1) GTEST_SKIP() << "ffprobe is not installed";
    EXPECT_EQ(frames, static_cast<int>(actions.size()) + 1) << name;
  }
}

TEST_F(Video, AbandonedVideoLeavesNothing) {
  if (!find_program("ffmpeg")) GTEST_SKIP() << "ffmpeg is not installed";
  {
    VideoWriter writer(path("cut.mp4"), VideoFormat::Mp4, 64, 64, 10);
    Image frame{64, 64, std::vector<std::uint8_t>(64 * 64 * 4, 255)};
    writer.add_frame(frame);
  }
  EXPECT_TRUE(fs::is_empty(dir_));
}

}  // namespace
}  // namespace farlab
