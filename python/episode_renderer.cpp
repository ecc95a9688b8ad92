#include "python/episode_renderer.h"

#include <fmt/format.h>
#include <pybind11/numpy.h>

#include <cstring>
#include <string>
#include <tuple>

#include "python/python_values.h"
#include "render/scene_figure.h"
#include "sim/episode_record.h"

namespace farlab::python {

namespace {

bool rgb_array_mode(py::handle mode) {
  if (mode.is_none()) return false;
  if (!PyUnicode_Check(mode.ptr()))
    throw py::type_error(fmt::format("render_mode: expected None or 'rgb_array', got {}", type_name(mode)));
  if (mode.cast<std::string>() != "rgb_array")
    throw py::value_error(
        fmt::format("render_mode: {} is not a render mode (None or 'rgb_array')", std::string(py::repr(mode))));
  return true;
}

}  // namespace

EpisodeRenderer::EpisodeRenderer(py::handle render_mode, py::handle render_size)
    : rgb_array_(rgb_array_mode(render_mode)) {
  std::tie(width_, height_) = int_pair_argument(render_size, "render_size", 64, 8192);
}

py::object EpisodeRenderer::mode() const { return rgb_array_ ? py::object(py::str("rgb_array")) : py::none(); }

py::object EpisodeRenderer::render(const Field& field, const std::vector<Action>& actions) {
  return image([&] { return render::episode_figure(field, replay(field, actions), ""); });
}

py::object EpisodeRenderer::render(const Field& field, const std::vector<JointAction>& actions) {
  return image([&] { return render::fleet_figure(field, replay_fleet(field, actions), ""); });
}

py::object EpisodeRenderer::image(const std::function<render::SceneFigure()>& figure) {
  if (!rgb_array_) return py::none();
  if (!renderer_) {
    renderer_ = std::make_unique<render::OffscreenRenderer>(width_, height_);
    // farlab-headless prints this warning on stderr; Python's way is a warning.
    if (const std::string& warning = renderer_->font_warning(); !warning.empty())
      if (PyErr_WarnEx(PyExc_RuntimeWarning, warning.c_str(), 1) != 0) throw py::error_already_set();
  }
  const render::Image& image = render::render_scene_figure(*renderer_, figure());
  py::array_t<std::uint8_t> out({image.height, image.width, 3});
  std::uint8_t* rgb = out.mutable_data();
  for (std::size_t i = 0, n = static_cast<std::size_t>(image.width) * image.height; i < n; ++i)
    std::memcpy(rgb + 3 * i, image.rgba.data() + 4 * i, 3);
  return out;
}

}  // namespace farlab::python
