#pragma once

#include <pybind11/pybind11.h>

#include <functional>
#include <memory>
#include <vector>

#include "render/offscreen_renderer.h"
#include "render/scene_figure.h"
#include "sim/cell.h"
#include "sim/field.h"
#include "sim/fleet.h"

namespace farlab::python {

namespace py = pybind11;

// render() of an Env and of a VectorEnv's episodes. With render_mode "rgb_array" the scene figure
// farlab-headless render draws of the episode so far, uint8 (height, width, 3); with None, None:
// Gymnasium's environments compute no frame without a render mode.
class EpisodeRenderer {
 public:
  // render_mode: None or "rgb_array"; render_size: (width, height), each 64..8192.
  EpisodeRenderer(py::handle render_mode, py::handle render_size);

  py::object render(const Field& field, const std::vector<Action>& actions);
  // A fleet's (SPEC section 10) from its joint actions.
  py::object render(const Field& field, const std::vector<JointAction>& actions);
  py::object mode() const;
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  bool rgb_array_;
  int width_;
  int height_;
  // The figure as an (height, width, 3) array, or None without "rgb_array".
  py::object image(const std::function<render::SceneFigure()>& figure);

  std::unique_ptr<render::OffscreenRenderer> renderer_;  // made on the first frame, then kept
};

}  // namespace farlab::python
