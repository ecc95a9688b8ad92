#pragma once

#include <pybind11/pybind11.h>

namespace farlab::python {

namespace py = pybind11;

// Scenario and trajectory files, replay, generation and presets (files.cpp).
void bind_files(py::module_& m);
// Env and VectorEnv (environments.cpp).
void bind_environments(py::module_& m);
// Forecasts of a spreading fire from an episode's present or a scenario's start (forecasts.cpp).
void bind_forecasts(py::module_& m);
// The planners by name (planners.cpp): the one place that knows the planner registry.
void bind_planners(py::module_& m);
// The generalist's training data, the oracle's choices on drawn fields (imitation.cpp).
void bind_imitation(py::module_& m);

}  // namespace farlab::python
