#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "app/flown_episode.h"
#include "render/frame_renderer.h"
#include "render/scene_figure.h"
#include "render/video_file.h"
#include "sim/episode_record.h"
#include "sim/field.h"

namespace farlab::app {

// The window's pictures and videos, drawn by the same FrameRenderer and figure code as
// farlab-headless render and video, into a framebuffer object of the window's OpenGL context,
// and written by the same writers. Call everything on the thread whose context is current.

// The figure of an episode's frame after `step` steps: render::episode_frame, or
// render::fleet_frame for a fleet's.
render::SceneFigure frame_of(const Field& field, const FlownEpisode& episode, std::string_view planner, int step);

// Writes a scene figure as a width x height PNG, atomically (a temporary file renamed into
// place). Throws std::runtime_error naming the path when it cannot be drawn or written.
void export_figure_png(const std::filesystem::path& path, const render::SceneFigure& figure, int width, int height);

// An episode's video (frame_of: one frame per step and the start, a fleet's or the lone UAV's) made a few frames
// per UI frame, so the window stays responsive. MP4, GIF or a folder of PNG frames, by the
// output's name (render::video_format_of); the output appears only once the last frame is in.
class VideoExport {
 public:
  // Throws std::invalid_argument for an output that names no video format or a null field,
  // render::VideoError when ffmpeg is missing or cannot start, std::runtime_error when the
  // frames cannot be drawn.
  VideoExport(std::filesystem::path output, std::shared_ptr<const Field> field, FlownEpisode episode,
              std::string planner, int width, int height, double fps);
  VideoExport(const VideoExport&) = delete;
  VideoExport& operator=(const VideoExport&) = delete;

  // Renders up to `frames` more frames and returns true while frames remain; after the last it
  // finishes the video (renamed into place) and returns false, as it does once cancelled. Throws
  // render::VideoError when ffmpeg fails, abandoning the video.
  bool advance(int frames);
  // The share of the frames written, 0 to 1.
  double progress() const;
  // Abandons the video: nothing is left behind.
  void cancel();
  const std::filesystem::path& output() const { return output_; }

 private:
  std::filesystem::path output_;
  std::shared_ptr<const Field> field_;
  FlownEpisode episode_;
  std::string planner_;
  int frames_ = 0;                               // steps of the episode and its start
  int next_ = 0;                                 // the step of the next frame
  std::unique_ptr<render::VideoWriter> writer_;  // none once finished or abandoned
  render::FrameRenderer renderer_;
};

}  // namespace farlab::app
