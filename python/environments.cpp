#include <pybind11/stl.h>

#include "python/bindings.h"
#include "python/env.h"
#include "python/vector_env.h"

namespace farlab::python {

void bind_environments(py::module_& m) {
  // dynamic_attr: the Python classes in farlab/__init__.py keep Gymnasium's attributes on them.
  py::class_<Env>(m, "Env", py::dynamic_attr(), "One episode on a field (farlab.Env wraps this).")
      .def(py::init<py::handle, py::handle, int, int>(), py::arg("scenario"), py::arg("seed") = 0,
           py::arg("render_width") = 512, py::arg("render_height") = 512)
      .def("_reset", &Env::reset, py::arg("seed") = py::none(), py::arg("fire_seed") = py::none())
      .def("step", &Env::step, py::arg("action"),
           "Flies one step, action 0..4 = N, E, S, W, L: (observation, reward, terminated, truncated, info), "
           "info holding the step's event and reward part.")
      .def("metrics", &Env::metrics, "The metrics of the episode so far (SPEC section 3), by name.")
      .def("trajectory", &Env::trajectory, py::arg("planner") = "python",
           "The episode so far as a trajectory file holds it (write it with farlab.write_trajectory).")
      .def("render", &Env::render, "The episode so far as farlab-headless render draws it: uint8 (height, width, 3).")
      .def_property_readonly("observation", &Env::observation, "The current observation (a copy).")
      .def_property_readonly("seed", &Env::seed)
      .def_property_readonly(
          "fire_seed",
          [](const Env& e) -> std::optional<std::uint64_t> {
            if (!e.field().dynamic()) return std::nullopt;
            return e.field().scenario().dynamics->seed;
          },
          "The realisation of the spreading fire the episode flies (SPEC section 7), None on a static field.")
      .def_property_readonly(
          "cell",
          [](const Env& e) {
            const Cell c = e.field().cell(e.state().cell);
            return py::make_tuple(c.x, c.y);
          },
          "The UAV's cell (x, y).")
      .def_property_readonly(
          "visited",
          [](const Env& e) {
            const auto& words = e.state().visited.words();  // PoI k is bit k % 64 of word k / 64
            py::object bits = py::int_(0);
            for (std::size_t i = words.size(); i-- > 0;)
              bits = (bits << py::int_(64)) | py::reinterpret_steal<py::object>(PyLong_FromUnsignedLongLong(words[i]));
            return bits;
          },
          "The visited PoIs as a bit mask (bit k: PoI k): with cell, the tabular state of SPEC section 4.")
      .def_property_readonly("steps", [](const Env& e) { return e.state().steps; })
      .def_property_readonly(
          "battery", [](const Env& e) { return e.state().battery; }, "En_T (Eq. 6).")
      .def_property_readonly("done", [](const Env& e) { return e.state().done(); })
      .def_property_readonly("width", [](const Env& e) { return e.field().width(); })
      .def_property_readonly("height", [](const Env& e) { return e.field().height(); })
      .def_property_readonly("poi_count", [](const Env& e) { return e.field().poi_count(); })
      .def_property_readonly("render_size",
                             [](const Env& e) { return py::make_tuple(e.render_width(), e.render_height()); })
      .def_property_readonly(
          "actions",
          [](const Env& e) {
            py::list out;
            for (Action a : e.actions()) out.append(static_cast<int>(a));
            return out;
          },
          "The actions of the episode so far.");

  py::class_<VectorEnv>(m, "VectorEnv", py::dynamic_attr(),
                        "n episodes stepped together (farlab.VectorEnv wraps this).")
      .def(py::init<py::handle, int, py::handle, bool>(), py::arg("scenario"), py::arg("n"), py::arg("seed") = 0,
           py::arg("copy") = true)
      .def("_reset", &VectorEnv::reset, py::arg("seed") = py::none())
      .def("step", &VectorEnv::step, py::arg("actions"),
           "Steps every episode with its action (an integer array of shape (n,)), resetting those that end: "
           "(observations, rewards, terminated, truncated, info).")
      .def("metrics", &VectorEnv::metrics, "Per slot, the metrics of the last episode that ended there, or None.")
      .def_property_readonly("num_envs", &VectorEnv::size)
      .def_property_readonly("seed", &VectorEnv::seed)
      .def_property_readonly("width", [](const VectorEnv& e) { return e.field().width(); })
      .def_property_readonly("height", [](const VectorEnv& e) { return e.field().height(); });
}

}  // namespace farlab::python
