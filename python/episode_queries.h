#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "python/flight_log.h"
#include "python/observed_episode.h"
#include "python/python_values.h"
#include "sim/reward_bounds.h"

namespace farlab::python {

namespace py = pybind11;

// A fleet's joint actions so far (SPEC section 10): per joint step a list of K ints, None for a
// UAV no longer flying.
py::list fleet_actions(const FleetLog& log, int size);

// The visited PoIs as a Python int: bit k for PoI k.
py::object visited_bits(const EpisodeState& state);
// The episode as a trajectory file holds it, `planner` (a str) naming its planner.
py::object trajectory_object(const Field& field, const std::vector<Action>& actions, py::handle planner);
// A fleet's, as a farlab-trajectory/3 file holds it.
py::object fleet_trajectory_object(const Field& field, const std::vector<JointAction>& actions, py::handle planner);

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
// observation(), render() and renderer(), and for a fleet's episode (SPEC section 10)
// fleet_state() (null for a lone UAV's), fleet_log() and fleet_metrics(): there cell and battery
// are per UAV, steps the joint steps, actions per joint step. The methods are private: farlab's
// Python classes give them their signatures.
template <typename Class>
void def_episode_queries(Class& c) {
  using T = typename Class::type;
  def_render_settings(c);
  def_reward_bounds(c);
  const auto xy = [](const Field& field, int index) {
    const Cell cell = field.cell(index);
    return py::make_tuple(cell.x, cell.y);
  };
  c.def_property_readonly("observation", &T::observation, "The current observation (a copy).")
      .def_property_readonly(
          "cell",
          [xy](const T& e) -> py::object {
            const FleetState* fleet = e.fleet_state();
            if (!fleet) return xy(e.field(), e.state().cell);
            py::list cells;
            for (int u = 0; u < fleet->size(); ++u) cells.append(xy(e.field(), fleet->uav(u).cell));
            return cells;
          },
          "The UAV's cell (x, y); a fleet's: a list of them, one per UAV.")
      .def_property_readonly(
          "visited", [](const T& e) { return visited_bits(e.fleet_state() ? e.fleet_state()->shared() : e.state()); },
          "The visited PoIs as a bit mask (bit k: PoI k): with cell, the tabular state of SPEC section 4.")
      .def_property_readonly(
          "steps", [](const T& e) { return e.fleet_state() ? e.fleet_state()->steps() : e.state().steps; },
          "Steps so far; a fleet's: joint steps.")
      .def_property_readonly(
          "battery",
          [](const T& e) -> py::object {
            const FleetState* fleet = e.fleet_state();
            if (!fleet) return py::float_(e.state().battery);
            py::list batteries;
            for (int u = 0; u < fleet->size(); ++u) batteries.append(fleet->uav(u).battery);
            return batteries;
          },
          "En_T (Eq. 6); a fleet's: a list, one per UAV.")
      .def_property_readonly("done",
                             [](const T& e) { return e.fleet_state() ? e.fleet_state()->done() : e.state().done(); })
      .def_property_readonly(
          "actions",
          [](const T& e) {
            if (const FleetState* fleet = e.fleet_state()) return fleet_actions(e.fleet_log(), fleet->size());
            py::list out;
            for (Action a : e.actions()) out.append(static_cast<int>(a));
            return out;
          },
          "The actions of the episode so far, as ints; a fleet's: per joint step a list, None for a UAV done.")
      .def_property_readonly("width", [](const T& e) { return e.field().width(); })
      .def_property_readonly("height", [](const T& e) { return e.field().height(); })
      .def_property_readonly("poi_count", [](const T& e) { return e.field().poi_count(); })
      .def_property_readonly(
          "fleet_size", [](const T& e) { return e.field().fleet_size(); },
          "The UAVs of the fleet (SPEC section 10): 1 for the lone UAV.")
      .def_property_readonly(
          "fire_seed",
          [](const T& e) -> std::optional<std::uint64_t> {
            if (!e.field().dynamic()) return std::nullopt;
            return e.field().scenario().dynamics->seed;
          },
          "The realisation of the spreading fire the episode flies (SPEC section 7), None on a static field.")
      .def("_metrics",
           [](const T& e) {
             return e.fleet_state() ? fleet_metrics_dict(e.fleet_metrics(), e.field())
                                    : metrics_dict(e.metrics(), e.field());
           })
      .def("_trajectory",
           [](const T& e, py::handle planner) {
             if (e.fleet_state()) return fleet_trajectory_object(e.field(), e.fleet_log().actions(), planner);
             return trajectory_object(e.field(), e.actions(), planner);
           })
      .def("_render", &T::render);
}

}  // namespace farlab::python
