#include "python/python_values.h"

#include <fmt/format.h>
#include <pybind11/numpy.h>

#include <algorithm>
#include <string>

#include "sim/json_reader.h"
#include "sim/scenario_file.h"
#include "sim/trajectory_file.h"

namespace farlab::python {

namespace {

// NumPy's bool type, looked up once and kept for the module's life (as step_names' tables are:
// releasing it from a static destructor would touch a finalised interpreter).
bool is_bool(py::handle value) {
  static PyObject* const numpy_bool = py::object(py::module_::import("numpy").attr("bool_")).release().ptr();
  return PyBool_Check(value.ptr()) || PyObject_TypeCheck(value.ptr(), reinterpret_cast<PyTypeObject*>(numpy_bool));
}

// The integer an int or NumPy integer holds, as a Python int; nothing for any other value.
std::optional<py::int_> python_int(py::handle value) {
  if (PyLong_CheckExact(value.ptr())) return py::reinterpret_borrow<py::int_>(value);
  if (is_bool(value) || !PyIndex_Check(value.ptr())) return std::nullopt;
  PyObject* index = PyNumber_Index(value.ptr());
  if (!index) throw py::error_already_set();
  return py::reinterpret_steal<py::int_>(index);
}

std::string printed(py::handle value) { return py::str(value); }

[[noreturn]] void wrong_type(py::handle value, std::string_view what, std::string_view expected) {
  throw py::type_error(fmt::format("{}: expected {}, got {}", what, expected, type_name(value)));
}

constexpr std::string_view kActions = "0..4 or N, E, S, W, L";

// The action a value names, or nothing; `other_type` then tells a value of another type from a
// bad int or letter.
std::optional<Action> to_action(py::handle value, bool& other_type) {
  other_type = false;
  if (PyUnicode_Check(value.ptr())) {
    Py_ssize_t size = 0;
    const char* text = PyUnicode_AsUTF8AndSize(value.ptr(), &size);
    if (!text) {  // a lone surrogate: no letter either
      PyErr_Clear();
      return std::nullopt;
    }
    return action_from_letter(std::string_view(text, static_cast<std::size_t>(size)));
  }
  const auto number = python_int(value);
  if (!number) {
    other_type = true;
    return std::nullopt;
  }
  int overflow = 0;
  const long action = PyLong_AsLongAndOverflow(number->ptr(), &overflow);
  if (overflow || action < 0 || action >= kActionCount) return std::nullopt;
  return static_cast<Action>(action);
}

[[noreturn]] void bad_action(py::handle value, std::string_view what, bool other_type) {
  if (other_type) wrong_type(value, what, fmt::format("an action ({})", kActions));
  const std::string shown = PyUnicode_Check(value.ptr()) ? py::repr(value) : py::str(value);
  throw py::value_error(fmt::format("{}: {} is not an action ({})", what, shown, kActions));
}

// The actions of a one-dimensional integer array, checked.
template <typename T>
void integer_actions(const py::array& given, std::string_view what, std::vector<Action>& out) {
  const auto array = py::array_t<T, py::array::c_style | py::array::forcecast>::ensure(given);
  const T* a = array.data();
  for (py::ssize_t i = 0; i < array.size(); ++i) {
    if (static_cast<std::uint64_t>(a[i]) >= static_cast<std::uint64_t>(kActionCount))  // a negative one too
      bad_action(py::int_(a[i]), fmt::format("{}[{}]", what, i), false);
    out.push_back(static_cast<Action>(a[i]));
  }
}

}  // namespace

std::string type_name(py::handle value) { return py::str(value.get_type().attr("__name__")); }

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
  if (!is_path(value)) wrong_type(value, what, "a path (str or os.PathLike)");
  return std::string(py::str(py::module_::import("os").attr("fspath")(value)));
}

Scenario scenario_argument(py::handle value) {
  if (py::isinstance<py::dict>(value)) return scenario_from_json(from_python(value, "scenario"), "scenario");
  if (!is_path(value)) wrong_type(value, "scenario", "a path or a dict in the scenario format");
  return read_scenario_file(path_argument(value, "scenario"));
}

Scenario scenario_argument(py::handle value, py::handle fleet) {
  Scenario s = scenario_argument(value);
  if (!fleet.is_none()) s.fleet = int_argument(fleet, "fleet", 1, kMaxFleet);
  return s;
}

int int_argument(py::handle value, std::string_view what, int lo, int hi) {
  const auto number = python_int(value);
  if (!number) wrong_type(value, what, "an int");
  int overflow = 0;
  const long long v = PyLong_AsLongLongAndOverflow(number->ptr(), &overflow);
  if (overflow || v < lo || v > hi)
    throw py::value_error(fmt::format("{}: {} is outside {}..{}", what, printed(*number), lo, hi));
  return static_cast<int>(v);
}

std::pair<int, int> int_pair_argument(py::handle value, std::string_view what, int lo, int hi) {
  if (!PyTuple_Check(value.ptr()) && !PyList_Check(value.ptr())) wrong_type(value, what, "(width, height)");
  if (const std::size_t n = py::len(value); n != 2)
    throw py::type_error(fmt::format("{}: expected (width, height), got a {} of {}", what, type_name(value), n));
  return {int_argument(PySequence_Fast_GET_ITEM(value.ptr(), 0), fmt::format("{}[0]", what), lo, hi),
          int_argument(PySequence_Fast_GET_ITEM(value.ptr(), 1), fmt::format("{}[1]", what), lo, hi)};
}

std::uint64_t seed_argument(py::handle value, std::string_view what) {
  const auto number = python_int(value);
  if (!number) wrong_type(value, what, "an int");
  const unsigned long long seed = PyLong_AsUnsignedLongLong(number->ptr());
  if (PyErr_Occurred()) {
    PyErr_Clear();
    throw py::value_error(fmt::format("{}: {} is outside 0..2**64-1", what, printed(*number)));
  }
  return seed;
}

double real_argument(py::handle value, std::string_view what) {
  if (is_bool(value) || !py::isinstance(value, py::module_::import("numbers").attr("Real")))
    wrong_type(value, what, "a number");
  const double v = PyFloat_AsDouble(value.ptr());
  if (v == -1.0 && PyErr_Occurred()) {  // an int too large for a double
    PyErr_Clear();
    throw py::value_error(fmt::format("{}: {} is too large", what, printed(value)));
  }
  return v;
}

bool bool_argument(py::handle value, std::string_view what) {
  if (!is_bool(value)) wrong_type(value, what, "a bool");
  return PyObject_IsTrue(value.ptr()) == 1;
}

std::string string_argument(py::handle value, std::string_view what) {
  if (!PyUnicode_Check(value.ptr())) wrong_type(value, what, "a str");
  return value.cast<std::string>();
}

Action action_argument(py::handle value, std::string_view what) {
  bool other_type = false;
  const auto action = to_action(value, other_type);
  if (!action) bad_action(value, what, other_type);
  return *action;
}

void action_sequence(py::handle value, std::string_view what, std::vector<Action>& out) {
  out.clear();
  bool other_type = false;
  const auto take = [&](py::handle entry, std::size_t i) {
    const auto action = to_action(entry, other_type);
    if (!action) bad_action(entry, fmt::format("{}[{}]", what, i), other_type);
    out.push_back(*action);
  };
  if (PyUnicode_Check(value.ptr())) {  // letters, as a trajectory file's actions read: "ESWNL"
    const Py_ssize_t n = PyUnicode_GetLength(value.ptr());
    for (Py_ssize_t i = 0; i < n; ++i) {
      const auto letter = py::reinterpret_steal<py::str>(PyUnicode_Substring(value.ptr(), i, i + 1));
      if (!letter) throw py::error_already_set();
      take(letter, static_cast<std::size_t>(i));
    }
    return;
  }
  if (PyList_Check(value.ptr()) || PyTuple_Check(value.ptr())) {
    for (Py_ssize_t i = 0, n = PySequence_Fast_GET_SIZE(value.ptr()); i < n; ++i)
      take(PySequence_Fast_GET_ITEM(value.ptr(), i), static_cast<std::size_t>(i));
    return;
  }
  const std::string expected = fmt::format("a str of letters or a sequence of actions ({})", kActions);
  const py::array array = py::array::ensure(value);
  if (!array) {
    PyErr_Clear();
    wrong_type(value, what, expected);
  }
  if (array.ndim() == 0) wrong_type(value, what, expected);
  if (array.ndim() != 1)
    throw py::value_error(fmt::format("{}: expected a one-dimensional sequence of actions, got shape {}", what,
                                      std::string(py::str(array.attr("shape")))));
  switch (array.dtype().kind()) {
    case 'i': return integer_actions<std::int64_t>(array, what, out);
    case 'u': return integer_actions<std::uint64_t>(array, what, out);
    case 'U':
    case 'O': {
      const py::list entries = array.attr("tolist")();
      for (std::size_t i = 0; i < entries.size(); ++i) take(PyList_GET_ITEM(entries.ptr(), i), i);
      return;
    }
    default:
      if (array.size() == 0) return;
      throw py::value_error(fmt::format("{}: expected integers or action letters, got dtype {}", what,
                                        std::string(py::str(array.dtype()))));
  }
}

py::dict metrics_dict(const Metrics& metrics, const Field& field) {
  return to_python(metrics_to_json(metrics, true, field.dynamic()));
}

JointAction joint_action_argument(py::handle value, std::string_view what, int size) {
  std::vector<Action> actions;
  action_sequence(value, what, actions);
  if (actions.size() != static_cast<std::size_t>(size))
    throw py::value_error(
        fmt::format("{}: expected {} actions, one per UAV of the fleet (an int array of shape ({},)), "
                    "got {}",
                    what, size, size, actions.size()));
  JointAction joint{};
  std::copy(actions.begin(), actions.end(), joint.begin());
  return joint;
}

void joint_action_rows(py::handle value, std::string_view what, int rows, int size, std::vector<Action>& out) {
  const std::string expected =
      fmt::format("an int array of shape ({}, {}), one action per UAV of each environment", rows, size);
  const py::array array = py::array::ensure(value);
  if (!array) {
    PyErr_Clear();
    wrong_type(value, what, expected);
  }
  if (array.ndim() != 2 || array.shape(0) != rows || array.shape(1) != size)
    throw py::value_error(
        fmt::format("{}: expected {}, got shape {}", what, expected, std::string(py::str(array.attr("shape")))));
  action_sequence(array.attr("reshape")(-1), what, out);
}

py::dict fleet_metrics_dict(const FleetMetrics& metrics, const Field& field) {
  py::dict out = metrics_dict(metrics.fleet, field);
  out["landed"] = metrics.landed;
  py::list uavs;
  for (int u = 0; u < metrics.size; ++u) {
    const UavMetrics& m = metrics.uavs[u];
    py::dict d;
    d["steps"] = m.steps;
    d["collisions"] = m.collisions;
    d["visited"] = m.visited;
    d["energy"] = m.energy;
    d["returned"] = m.returned;
    d["reward"] = m.reward;
    uavs.append(d);
  }
  out["uavs"] = uavs;
  return out;
}

}  // namespace farlab::python
