#pragma once

#include <sys/types.h>

#include <cstdio>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

#include "render/image.h"

namespace farlab::render {

enum class VideoFormat { Mp4, Gif, Frames };

// The format an output asks for: PNG frames for a folder ("DIR/" or an existing folder),
// else by extension .mp4 or .gif (any case); nothing for anything else.
std::optional<VideoFormat> video_format_of(std::string_view output);

// The program's path if it is an executable file on PATH.
std::optional<std::filesystem::path> find_program(std::string_view name);

// A video that cannot be made: ffmpeg missing, failing, or its output not writable.
struct VideoError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Writes frames as a video: MP4 (H.264, yuv420p, padded to even sides) or GIF (a palette per
// frame) by streaming raw RGBA to the ffmpeg program through a pipe, or PNG frames
// frame-000000.png, ... in a folder. Output goes to a temporary name beside the target and is
// renamed into place by finish(), so a reader never sees a part; an unfinished writer removes it.
class VideoWriter {
 public:
  // Throws VideoError when ffmpeg is missing or cannot start, std::invalid_argument when a
  // frame folder already holds files other than an earlier video's frames.
  VideoWriter(std::filesystem::path output, VideoFormat format, int width, int height, double fps);
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  // Adds one frame of the size given at construction.
  void add_frame(const Image& frame);
  // Completes the video and renames it into place; throws VideoError if ffmpeg failed.
  void finish();
  int frames() const { return frames_; }

 private:
  void abandon();
  [[noreturn]] void fail_with_ffmpeg_output(const std::string& what);

  std::filesystem::path output_;
  std::filesystem::path temporary_;
  VideoFormat format_;
  int width_, height_;
  int frames_ = 0;
  pid_t ffmpeg_ = -1;
  int pipe_ = -1;             // write end of ffmpeg's standard input
  std::FILE* log_ = nullptr;  // ffmpeg's standard error
  bool finished_ = false;
};

}  // namespace farlab::render
