#include <pybind11/pybind11.h>

#include <system_error>

#include "python/bindings.h"
#include "python/observed_episode.h"
#include "python/step_names.h"
#include "sim/file_error.h"

namespace py = pybind11;

PYBIND11_MODULE(_farlab, m) {
  using namespace farlab::python;
  m.doc() = "farlab's environment, files and planners (the C++ side of the farlab package)";
  // A file that cannot be read is bad input like a bad argument: ValueError, with the one-line
  // message farlab-headless prints ("FILE: FIELD: PROBLEM").
  static py::exception<farlab::FileError> file_error(m, "FileError", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const farlab::FileError& e) {
      PyErr_SetString(file_error.ptr(), e.what());
    } catch (const std::system_error& e) {
      PyErr_SetString(PyExc_OSError, e.what());
    }
  });
  py::tuple events(kEventNames.size());
  for (std::size_t i = 0; i < kEventNames.size(); ++i) events[i] = py::str(kEventNames[i]);
  m.attr("EVENTS") = events;
  py::tuple parts(kRewardPartNames.size());
  for (std::size_t i = 0; i < kRewardPartNames.size(); ++i) parts[i] = py::str(kRewardPartNames[i]);
  m.attr("REWARD_PARTS") = parts;
  m.attr("ACTIONS") = py::make_tuple("N", "E", "S", "W", "L");
  m.attr("PLANES") = py::make_tuple("fire", "obstacle", "unvisited_high", "unvisited_moderate", "unvisited_low", "uav",
                                    "base", "battery");
  static_assert(kPlanes == 8);
  bind_files(m);
  bind_environments(m);
  bind_planners(m);
  bind_forecasts(m);
  bind_imitation(m);
}
