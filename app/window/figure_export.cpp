#include "app/window/figure_export.h"

#include <fmt/format.h>

#include <stdexcept>

#include "app/window/framebuffer_target.h"
#include "render/png_file.h"
#include "sim/trajectory.h"

namespace farlab::app {

namespace {

const render::Image& draw_figure(render::FrameRenderer& renderer, const render::SceneFigure& figure) {
  return renderer.render([&](ImDrawList* dl, ImVec2 size, const render::Fonts& fonts) {
    render::draw_scene_figure(dl, ImVec2(0, 0), size, figure, fonts, false);  // cleared to paper
  });
}

render::VideoFormat format_of(const std::filesystem::path& output) {
  const auto format = render::video_format_of(output.string());
  if (!format)
    throw std::invalid_argument(
        fmt::format("{}: name a video OUT.mp4 or OUT.gif, or a folder DIR/ for PNG frames", output.string()));
  return *format;
}

const Field& non_null(const std::shared_ptr<const Field>& field) {
  if (!field) throw std::invalid_argument("a video export needs a field");
  return *field;
}

}  // namespace

void export_figure_png(const std::filesystem::path& path, const render::SceneFigure& figure, int width, int height) {
  render::Image image;
  try {
    render::FrameRenderer renderer(std::make_unique<FramebufferTarget>(width, height));
    image = draw_figure(renderer, figure);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(fmt::format("{}: {}", path.string(), e.what()));
  }
  render::write_png_file(path, image);  // its errors name the path already
}

render::SceneFigure frame_of(const Field& field, const FlownEpisode& episode, std::string_view planner, int step) {
  if (const auto* fleet = std::get_if<FleetRecord>(&episode)) return render::fleet_frame(field, *fleet, planner, step);
  return render::episode_frame(field, std::get<EpisodeRecord>(episode), planner, step);
}

VideoExport::VideoExport(std::filesystem::path output, std::shared_ptr<const Field> field, FlownEpisode episode,
                         std::string planner, int width, int height, double fps)
    : output_(std::move(output)),
      field_(std::move(field)),
      episode_(std::move(episode)),
      planner_(std::move(planner)),
      frames_((static_cast<void>(non_null(field_)), steps_of(episode_) + 1)),  // a null field throws first
      writer_(std::make_unique<render::VideoWriter>(output_, format_of(output_), width, height, fps)),
      renderer_(std::make_unique<FramebufferTarget>(width, height)) {}

bool VideoExport::advance(int frames) {
  if (!writer_) return false;
  try {
    for (int i = 0; i < frames && next_ < frames_; ++i, ++next_)
      writer_->add_frame(draw_figure(renderer_, frame_of(*field_, episode_, planner_, next_)));
    if (next_ < frames_) return true;
    writer_->finish();
  } catch (...) {
    writer_.reset();  // an unfinished writer removes what it wrote
    throw;
  }
  writer_.reset();
  return false;
}

double VideoExport::progress() const { return static_cast<double>(next_) / frames_; }

void VideoExport::cancel() { writer_.reset(); }

}  // namespace farlab::app
