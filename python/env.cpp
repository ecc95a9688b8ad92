#include "python/env.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstring>

#include "python/step_names.h"
#include "render/scene_figure.h"
#include "sim/fire_realisation.h"
#include "sim/trajectory_file.h"

namespace farlab::python {

namespace {

void check_render_size(int width, int height) {
  for (const auto& [name, value] : {std::pair{"render_size[0]", width}, std::pair{"render_size[1]", height}})
    if (value < 64 || value > 8192) throw py::value_error(fmt::format("{}: {} is outside 64..8192", name, value));
}

}  // namespace

Env::Env(py::handle scenario, py::handle seed, int render_width, int render_height)
    : scenario_field_(std::make_shared<const Field>(scenario_argument(scenario))),
      field_(scenario_field_),
      episode_(*field_),
      obs_(static_cast<std::size_t>(observation_floats(*field_))),
      seed_(seed_argument(seed)),
      render_width_(render_width),
      render_height_(render_height) {
  check_render_size(render_width, render_height);
  episode_.reset(*field_, obs_);
}

py::array_t<float> Env::observation() const {
  py::array_t<float> out({kPlanes, field_->height(), field_->width()});
  std::memcpy(out.mutable_data(), obs_.data(), obs_.size() * sizeof(float));
  return out;
}

py::tuple Env::reset(py::handle seed, py::handle fire_seed) {
  const auto realisation = optional_seed_argument(fire_seed, "options['fire_seed']");
  if (realisation && !scenario_field_->dynamic())
    throw py::value_error("options['fire_seed']: the field's fire does not spread (its scenario has no dynamics)");
  if (const auto given = optional_seed_argument(seed)) seed_ = *given;
  field_ =
      realisation ? std::make_shared<const Field>(fire_realisation(*scenario_field_, *realisation)) : scenario_field_;
  episode_.reset(*field_, obs_);
  actions_.clear();
  return py::make_tuple(observation(), py::dict());
}

py::tuple Env::step(py::handle action) {
  const Action a = action_argument(action);
  if (episode_.state().done()) throw std::runtime_error("step: the episode has ended: call reset() first");
  const StepResult r = episode_.step(*field_, a, obs_);
  actions_.push_back(a);
  py::dict info;
  info[event_key()] = event_name(r.event);
  info[reward_part_key()] = reward_part_name(r.part);
  return py::make_tuple(observation(), r.reward, terminated(r.end), truncated(r.end), std::move(info));
}

py::object Env::trajectory(const std::string& planner) const {
  return to_python(trajectory_to_json(make_trajectory(*field_, planner, replay(*field_, actions_))));
}

py::array_t<std::uint8_t> Env::render() {
  if (!renderer_) {
    renderer_ = std::make_unique<render::OffscreenRenderer>(render_width_, render_height_);
    // farlab-headless prints this warning on stderr; Python's way is a warning.
    if (const std::string& warning = renderer_->font_warning(); !warning.empty())
      if (PyErr_WarnEx(PyExc_RuntimeWarning, warning.c_str(), 1) != 0) throw py::error_already_set();
  }
  const render::Image& image =
      render::render_scene_figure(*renderer_, render::episode_figure(*field_, replay(*field_, actions_), ""));
  py::array_t<std::uint8_t> out({image.height, image.width, 3});
  std::uint8_t* rgb = out.mutable_data();
  for (std::size_t i = 0, n = static_cast<std::size_t>(image.width) * image.height; i < n; ++i)
    std::memcpy(rgb + 3 * i, image.rgba.data() + 4 * i, 3);
  return out;
}

}  // namespace farlab::python
