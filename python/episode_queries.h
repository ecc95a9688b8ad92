#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstdint>
#include <optional>
#include <vector>

#include "python/observed_episode.h"
#include "python/python_values.h"
#include "sim/reward_bounds.h"

namespace farlab::python {

namespace py = pybind11;

// The visited PoIs as a Python int: bit k for PoI k.
py::object visited_bits(const EpisodeState& state);
// The episode as a trajectory file holds it, `planner` (a str) naming its planner.
py::object trajectory_object(const Field& field, const std::vector<Action>& actions, py::handle planner);

// render_mode and render_size of what renders episodes (Env, VectorEnv and its episodes): T gives renderer().
template <typename Class>
void def_render_settings(Class& c) {
  using T = typename Class::type;
  c.def_property_readonly("render_mode", [](const T& e) {
     return e.renderer().mode();
   }).def_property_readonly("render_size", [](const T& e) {
    return py::make_tuple(e.renderer().width(), e.renderer().height());
  });
}

// The bounds of each part of one step's vector reward on the field ((low, high), 4 each), for the
// Python classes' reward spaces. T gives field().
template <typename Class>
void def_reward_bounds(Class& c) {
  using T = typename Class::type;
  c.def_property_readonly("_reward_bounds", [](const T& e) {
    const RewardBounds bounds = reward_bounds(e.field());
    return py::make_tuple(py::cast(bounds.low), py::cast(bounds.high));
  });
}

// What an Env tells of its episode, bound once for Env and for a VectorEnv's episodes (which
// VectorEnv.call and get_attr reach). T gives field(), state(), actions(), metrics(),
// observation(), render() and renderer(). The methods are private: farlab's Python classes give
// them their signatures.
template <typename Class>
void def_episode_queries(Class& c) {
  using T = typename Class::type;
  def_render_settings(c);
  def_reward_bounds(c);
  c.def_property_readonly("observation", &T::observation, "The current observation (a copy).")
      .def_property_readonly(
          "cell",
          [](const T& e) {
            const Cell cell = e.field().cell(e.state().cell);
            return py::make_tuple(cell.x, cell.y);
          },
          "The UAV's cell (x, y).")
      .def_property_readonly(
          "visited", [](const T& e) { return visited_bits(e.state()); },
          "The visited PoIs as a bit mask (bit k: PoI k): with cell, the tabular state of SPEC section 4.")
      .def_property_readonly("steps", [](const T& e) { return e.state().steps; })
      .def_property_readonly(
          "battery", [](const T& e) { return e.state().battery; }, "En_T (Eq. 6).")
      .def_property_readonly("done", [](const T& e) { return e.state().done(); })
      .def_property_readonly(
          "actions",
          [](const T& e) {
            py::list out;
            for (Action a : e.actions()) out.append(static_cast<int>(a));
            return out;
          },
          "The actions of the episode so far, as ints.")
      .def_property_readonly("width", [](const T& e) { return e.field().width(); })
      .def_property_readonly("height", [](const T& e) { return e.field().height(); })
      .def_property_readonly("poi_count", [](const T& e) { return e.field().poi_count(); })
      .def_property_readonly(
          "fire_seed",
          [](const T& e) -> std::optional<std::uint64_t> {
            if (!e.field().dynamic()) return std::nullopt;
            return e.field().scenario().dynamics->seed;
          },
          "The realisation of the spreading fire the episode flies (SPEC section 7), None on a static field.")
      .def("_metrics", [](const T& e) { return metrics_dict(e.metrics(), e.field()); })
      .def("_trajectory",
           [](const T& e, py::handle planner) { return trajectory_object(e.field(), e.actions(), planner); })
      .def("_render", &T::render);
}

}  // namespace farlab::python
