#include "python/python_values.h"

#include <fmt/format.h>

#include <string>

#include "sim/json_reader.h"
#include "sim/scenario_file.h"
#include "sim/trajectory_file.h"

namespace farlab::python {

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
    throw py::type_error(fmt::format("{}: expected a path (str or os.PathLike), got {}", what,
                                     std::string(py::str(value.get_type().attr("__name__")))));
  return std::string(py::str(py::module_::import("os").attr("fspath")(value)));
}

Scenario scenario_argument(py::handle value) {
  if (py::isinstance<py::dict>(value)) return scenario_from_json(from_python(value, "scenario"), "scenario");
  if (!is_path(value))
    throw py::type_error(fmt::format("scenario: expected a path or a dict in the scenario format, got {}",
                                     std::string(py::str(value.get_type().attr("__name__")))));
  return read_scenario_file(path_argument(value, "scenario"));
}

py::dict metrics_dict(const Metrics& metrics) { return to_python(metrics_to_json(metrics, true)); }

}  // namespace farlab::python
