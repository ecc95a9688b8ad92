#include "render/video_file.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <system_error>
#include <vector>

#include "render/png_file.h"

extern char** environ;

namespace farlab::render {

namespace fs = std::filesystem;

namespace {

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// frame-NNNNNN.png, the names VideoWriter gives frames.
bool is_frame_file(const fs::path& p) {
  const std::string name = p.filename().string();
  if (name.size() != 16 || !name.starts_with("frame-") || !name.ends_with(".png")) return false;
  return std::all_of(name.begin() + 6, name.begin() + 12, [](unsigned char c) { return std::isdigit(c); });
}

// Frame files of an earlier video are the only thing a frame folder may already hold.
bool holds_only_frames(const fs::path& folder) {
  for (const auto& e : fs::directory_iterator(folder))
    if (!e.is_regular_file() || !is_frame_file(e.path())) return false;
  return true;
}

std::string ffmpeg_not_found() {
  return "ffmpeg not found on PATH: install it (Debian package ffmpeg), or write PNG frames with -o DIR/";
}

// SIGPIPE would kill the program when ffmpeg stops reading; a failed write says it instead.
class IgnoreSigpipe {
 public:
  IgnoreSigpipe() {
    struct sigaction ignore {};
    ignore.sa_handler = SIG_IGN;
    sigaction(SIGPIPE, &ignore, &previous_);
  }
  ~IgnoreSigpipe() { sigaction(SIGPIPE, &previous_, nullptr); }

 private:
  struct sigaction previous_ {};
};

}  // namespace

std::optional<VideoFormat> video_format_of(std::string_view output) {
  if (output.empty()) return std::nullopt;
  std::error_code ec;
  if (output.back() == '/' || fs::is_directory(fs::path(output), ec)) return VideoFormat::Frames;
  const std::string ext = lower(fs::path(output).extension().string());
  if (ext == ".mp4") return VideoFormat::Mp4;
  if (ext == ".gif") return VideoFormat::Gif;
  return std::nullopt;
}

std::optional<fs::path> find_program(std::string_view name) {
  const auto runnable = [](const fs::path& p) {
    std::error_code ec;
    return fs::is_regular_file(p, ec) && ::access(p.c_str(), X_OK) == 0;
  };
  if (name.find('/') != std::string_view::npos) return runnable(name) ? std::optional<fs::path>(name) : std::nullopt;
  const char* path = std::getenv("PATH");
  if (!path) return std::nullopt;
  for (std::string_view rest = path;;) {
    const std::size_t colon = rest.find(':');
    const std::string_view dir = rest.substr(0, colon);
    const fs::path candidate = fs::path(dir.empty() ? "." : std::string(dir)) / std::string(name);
    if (runnable(candidate)) return candidate;
    if (colon == std::string_view::npos) return std::nullopt;
    rest.remove_prefix(colon + 1);
  }
}

VideoWriter::VideoWriter(fs::path output, VideoFormat format, int width, int height, double fps)
    : output_(std::move(output)), format_(format), width_(width), height_(height) {
  if (!output_.has_filename()) output_ = output_.parent_path();  // "DIR/"
  const fs::path folder = output_.has_parent_path() ? output_.parent_path() : fs::path(".");
  temporary_ = folder / fmt::format(".{}.{}.tmp", output_.filename().string(), ::getpid());
  std::error_code ec;
  if (format_ == VideoFormat::Frames) {
    if (fs::exists(output_, ec) && (!fs::is_directory(output_, ec) || !holds_only_frames(output_)))
      throw std::invalid_argument(
          fmt::format("{}: holds other files than frame-NNNNNN.png; give a new or empty folder", output_.string()));
    if (!fs::create_directory(temporary_, ec))
      throw VideoError(fmt::format("{}: cannot write: {}", output_.string(), ec ? ec.message() : "exists"));
    return;
  }

  const auto ffmpeg = find_program("ffmpeg");
  if (!ffmpeg) throw VideoError(ffmpeg_not_found());
  std::vector<std::string> args = {"ffmpeg",
                                   "-hide_banner",
                                   "-loglevel",
                                   "error",
                                   "-nostdin",
                                   "-y",
                                   "-f",
                                   "rawvideo",
                                   "-pixel_format",
                                   "rgba",
                                   "-video_size",
                                   fmt::format("{}x{}", width, height),
                                   "-framerate",
                                   fmt::format("{}", fps),
                                   "-i",
                                   "pipe:0"};
  if (format_ == VideoFormat::Mp4) {
    // yuv420p, the H.264 profile every player decodes, needs even sides: pad with paper white.
    // veryfast: flat figures compress as well as with slower presets, at two thirds of the CPU.
    args.insert(args.end(), {"-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2:color=white", "-c:v", "libx264", "-preset",
                             "veryfast", "-crf", "18", "-pix_fmt", "yuv420p", "-movflags", "+faststart", "-f", "mp4"});
  } else {
    // A palette per frame: streams without holding every frame until the end, and keeps the
    // figure's flat colours exact.
    args.insert(args.end(), {"-vf", "split[a][b];[a]palettegen=stats_mode=single[p];[b][p]paletteuse=new=1:dither=none",
                             "-f", "gif"});
  }
  args.push_back(temporary_.string());

  log_ = std::tmpfile();
  int fds[2];
  if (!log_ || ::pipe2(fds, O_CLOEXEC) != 0)
    throw VideoError(fmt::format("cannot start ffmpeg: {}", std::strerror(errno)));
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[0], 0);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, ::fileno(log_), 2);
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  sigset_t defaults;
  sigemptyset(&defaults);
  sigaddset(&defaults, SIGPIPE);
  posix_spawnattr_setsigdefault(&attributes, &defaults);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGDEF);
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const int spawned = ::posix_spawn(&ffmpeg_, ffmpeg->c_str(), &actions, &attributes, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attributes);
  ::close(fds[0]);
  if (spawned != 0) {
    ::close(fds[1]);
    ffmpeg_ = -1;
    throw VideoError(fmt::format("cannot start {}: {}", ffmpeg->string(), std::strerror(spawned)));
  }
  pipe_ = fds[1];
}

VideoWriter::~VideoWriter() {
  if (!finished_) abandon();
  if (log_) std::fclose(log_);
}

void VideoWriter::abandon() {
  if (pipe_ >= 0) ::close(pipe_), pipe_ = -1;
  if (ffmpeg_ > 0) {
    ::kill(ffmpeg_, SIGKILL);
    ::waitpid(ffmpeg_, nullptr, 0);
    ffmpeg_ = -1;
  }
  std::error_code ec;
  fs::remove_all(temporary_, ec);
}

void VideoWriter::fail_with_ffmpeg_output(const std::string& what) {
  std::string last;
  if (log_) {
    std::fflush(log_);
    std::rewind(log_);
    char line[1024];
    while (std::fgets(line, sizeof line, log_)) {
      std::string s(line);
      while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
      if (!s.empty()) last = s;
    }
  }
  abandon();
  throw VideoError(fmt::format("ffmpeg {}{}{}", what, last.empty() ? "" : ": ", last));
}

void VideoWriter::add_frame(const Image& frame) {
  if (frame.width != width_ || frame.height != height_)
    throw std::invalid_argument(
        fmt::format("video frame {}x{}: the video is {}x{}", frame.width, frame.height, width_, height_));
  if (format_ == VideoFormat::Frames) {
    const fs::path file = temporary_ / fmt::format("frame-{:06}.png", frames_);
    const std::string png = encode_png(frame);
    std::ofstream out(file, std::ios::binary);
    out.write(png.data(), static_cast<std::streamsize>(png.size()));
    if (!out.flush()) throw VideoError(fmt::format("{}: cannot write", output_.string()));
    ++frames_;
    return;
  }
  IgnoreSigpipe no_sigpipe;
  const char* data = reinterpret_cast<const char*>(frame.rgba.data());
  for (std::size_t left = frame.rgba.size(); left > 0;) {
    const ssize_t n = ::write(pipe_, data, left);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) fail_with_ffmpeg_output("stopped reading frames");
    data += n;
    left -= static_cast<std::size_t>(n);
  }
  ++frames_;
}

void VideoWriter::finish() {
  std::error_code ec;
  if (format_ == VideoFormat::Frames) {
    if (fs::is_directory(output_, ec)) {
      // An earlier video's frames (checked when this writer started): replaced as a whole.
      if (!holds_only_frames(output_))
        throw std::invalid_argument(fmt::format("{}: holds other files than frame-NNNNNN.png", output_.string()));
      fs::remove_all(output_, ec);
    }
  } else {
    ::close(pipe_);
    pipe_ = -1;
    int status = 0;
    while (::waitpid(ffmpeg_, &status, 0) < 0 && errno == EINTR) {
    }
    ffmpeg_ = -1;
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) fail_with_ffmpeg_output("failed");
  }
  fs::rename(temporary_, output_, ec);
  if (ec) {
    abandon();
    throw VideoError(fmt::format("{}: cannot write: {}", output_.string(), ec.message()));
  }
  finished_ = true;
}

}  // namespace farlab::render
