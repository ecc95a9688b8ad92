#include "python/bindings.h"
#include "python/env.h"
#include "python/episode_queries.h"
#include "python/vector_env.h"

namespace farlab::python {

// Every argument is a handle, checked by python_values.h's converters; the public signatures,
// defaults and documentation are the Python classes' (farlab/env.py, farlab/vector_env.py).
void bind_environments(py::module_& m) {
  // dynamic_attr: the Python classes keep Gymnasium's attributes on them.
  py::class_<Env> env(m, "Env", py::dynamic_attr(), "One episode on a field (farlab.Env wraps this).");
  env.def(py::init<py::handle, py::handle, py::handle, py::handle, py::handle>())
      .def("_reset", &Env::reset)
      .def("_step", &Env::step)
      .def_property_readonly("seed", &Env::seed);
  def_episode_queries(env);

  py::class_<VectorEnv> vector(m, "VectorEnv", py::dynamic_attr(),
                               "n episodes stepped together (farlab.VectorEnv wraps this).");
  vector.def(py::init<py::handle, py::handle, py::handle, py::handle, py::handle, py::handle, py::handle>())
      .def("_reset", &VectorEnv::reset)
      .def("_step", &VectorEnv::step)
      .def("_metrics", &VectorEnv::metrics)
      .def_property_readonly("num_envs", &VectorEnv::size)
      .def_property_readonly("seed", &VectorEnv::seed)
      .def_property_readonly("width", [](const VectorEnv& e) { return e.field().width(); })
      .def_property_readonly("height", [](const VectorEnv& e) { return e.field().height(); })
      .def_property_readonly("fleet_size", [](const VectorEnv& e) { return e.field().fleet_size(); });
  def_render_settings(vector);
  def_reward_bounds(vector);

  py::class_<VectorEnvSlot> slot(m, "VectorEnvSlot", "One of a VectorEnv's episodes (what its call() reaches).");
  slot.def(py::init<VectorEnv&, int>(), py::keep_alive<1, 2>());
  def_episode_queries(slot);
}

}  // namespace farlab::python
