#include "python/python_values.h"

#include <fmt/format.h>

#include <string>

#include "sim/json_reader.h"
#include "sim/scenario_file.h"
#include "sim/trajectory_file.h"

namespace farlab::python {

namespace {

std::string type_name(py::handle value) { return py::str(value.get_type().attr("__name__")); }

}  // namespace

py::object to_python(const nlohmann::ordered_json& json) {
  return py::module_::import("json").attr("loads")(json.dump());
}

nlohmann::json from_python(py::handle value, std::string_view source) {
  const std::string text = py::str(py::module_::import("json").attr("dumps")(value));
  return parse_json_text(text, source);
}

bool is_path(py::handle value) {
  return py::isinstance<py::str>(value) || py::isinstance(value, py::module_::import("os").attr("PathLike"));
}

std::filesystem::path path_argument(py::handle value, std::string_view what) {
  if (!is_path(value))
    throw py::type_error(fmt::format("{}: expected a path (str or os.PathLike), got {}", what, type_name(value)));
  return std::string(py::str(py::module_::import("os").attr("fspath")(value)));
}

Scenario scenario_argument(py::handle value) {
  if (py::isinstance<py::dict>(value)) return scenario_from_json(from_python(value, "scenario"), "scenario");
  if (!is_path(value))
    throw py::type_error(
        fmt::format("scenario: expected a path or a dict in the scenario format, got {}", type_name(value)));
  return read_scenario_file(path_argument(value, "scenario"));
}

std::uint64_t seed_argument(py::handle value, std::string_view what) {
  if (!PyLong_Check(value.ptr()) && !PyIndex_Check(value.ptr()))
    throw py::type_error(fmt::format("{}: expected an int, got {}", what, type_name(value)));
  const py::object index = py::reinterpret_steal<py::object>(PyNumber_Index(value.ptr()));
  if (!index) throw py::error_already_set();
  const unsigned long long seed = PyLong_AsUnsignedLongLong(index.ptr());
  if (PyErr_Occurred()) {
    PyErr_Clear();
    throw py::value_error(fmt::format("{}: {} is outside 0..2**64-1", what, std::string(py::str(value))));
  }
  return seed;
}

std::optional<std::uint64_t> optional_seed_argument(py::handle value, std::string_view what) {
  if (value.is_none()) return std::nullopt;
  return seed_argument(value, what);
}

Action action_argument(py::handle value) {
  long action = -1;
  int overflow = 0;
  if (PyLong_CheckExact(value.ptr())) {
    action = PyLong_AsLongAndOverflow(value.ptr(), &overflow);
  } else if (PyIndex_Check(value.ptr())) {  // NumPy integers, bool
    const py::object index = py::reinterpret_steal<py::object>(PyNumber_Index(value.ptr()));
    if (!index) throw py::error_already_set();
    action = PyLong_AsLongAndOverflow(index.ptr(), &overflow);
  } else {
    throw py::type_error(fmt::format("action: expected an int 0..4 (N, E, S, W, L), got {}", type_name(value)));
  }
  if (overflow || action < 0 || action >= kActionCount)
    throw py::value_error(
        fmt::format("action: {} is not an action (0..4 = N, E, S, W, L)", std::string(py::str(value))));
  return static_cast<Action>(action);
}

py::dict metrics_dict(const Metrics& metrics, const Field& field) {
  return to_python(metrics_to_json(metrics, true, field.dynamic()));
}

}  // namespace farlab::python
