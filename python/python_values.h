#pragma once

#include <pybind11/pybind11.h>

#include <climits>
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "sim/cell.h"
#include "sim/field.h"
#include "sim/fleet_metrics.h"
#include "sim/metrics.h"
#include "sim/scenario.h"

namespace farlab::python {

namespace py = pybind11;

// A JSON document as Python values (dicts, lists, numbers, strings, None), through Python's json.
py::object to_python(const nlohmann::ordered_json& json);
// Python values as a JSON document; FileError naming `source` when they are not JSON.
nlohmann::json from_python(py::handle value, std::string_view source);

// The name of a value's type, as the messages below write it ("got float").
std::string type_name(py::handle value);

// Every argument of the module goes through one of these: a value of the wrong type is a one-line
// TypeError and one out of range a one-line ValueError, each naming the argument `what` (pybind11's
// own conversions would answer with a dump of the signatures instead).

// True for a str or an os.PathLike.
bool is_path(py::handle value);
// A str or os.PathLike as a path.
std::filesystem::path path_argument(py::handle value, std::string_view what);
// A scenario given as a path to a scenario file or as a dict in the scenario format.
Scenario scenario_argument(py::handle value);
// The same, flown by a fleet of `fleet` UAVs (SPEC section 10: an int 1..8) unless it is None.
Scenario scenario_argument(py::handle value, py::handle fleet);

// An int or NumPy integer in lo..hi. A bool is not one: True is no count, size or seed.
int int_argument(py::handle value, std::string_view what, int lo = INT_MIN, int hi = INT_MAX);
// Two ints in lo..hi each, as a tuple or list: (width, height).
std::pair<int, int> int_pair_argument(py::handle value, std::string_view what, int lo = INT_MIN, int hi = INT_MAX);
// A seed: an int in 0..2**64-1.
std::uint64_t seed_argument(py::handle value, std::string_view what = "seed");
// A real number: an int or a float (NumPy's too), not a bool.
double real_argument(py::handle value, std::string_view what);
// A bool (or NumPy bool). An int is not one: copy=1 is more likely a slip than a choice.
bool bool_argument(py::handle value, std::string_view what);
// A str.
std::string string_argument(py::handle value, std::string_view what);

// None as nothing, else the value as the converter above for T takes it.
template <typename T>
std::optional<T> optional_argument(py::handle value, std::string_view what) {
  if (value.is_none()) return std::nullopt;
  if constexpr (std::is_same_v<T, int>) {
    return int_argument(value, what);
  } else if constexpr (std::is_same_v<T, std::pair<int, int>>) {
    return int_pair_argument(value, what);
  } else if constexpr (std::is_same_v<T, std::uint64_t>) {
    return seed_argument(value, what);
  } else if constexpr (std::is_same_v<T, double>) {
    return real_argument(value, what);
  } else {
    static_assert(std::is_same_v<T, std::string>, "no converter for T");
    return string_argument(value, what);
  }
}

// An action: an int (or NumPy integer) 0..4 or its letter in trajectory files, "N", "E", "S", "W", "L".
Action action_argument(py::handle value, std::string_view what = "action");
// Actions into `out`: a str of letters ("ESWNL"), or a sequence or one-dimensional array of actions
// (ints or letters, as action_argument takes them). A bad entry is named by its index: actions[3].
void action_sequence(py::handle value, std::string_view what, std::vector<Action>& out);

// A fleet's joint action (SPEC section 10): `size` actions, one per UAV, as action_sequence takes
// them (an int array of shape (size,), a list, or a str of letters); a done UAV's entry is read by
// no one, but must be an action. A wrong count is a ValueError naming the shape expected.
JointAction joint_action_argument(py::handle value, std::string_view what, int size);
// The joint actions of `rows` fleets of `size` UAVs into `out`, row-major (rows * size of them):
// an int array (or nested lists) of shape (rows, size). Another shape is a ValueError naming both.
void joint_action_rows(py::handle value, std::string_view what, int rows, int size, std::vector<Action>& out);

// The metrics under the names a trajectory file of the field gives them (SPEC sections 3 and 7:
// `lost` and the visits per class on a dynamic field).
py::dict metrics_dict(const Metrics& metrics, const Field& field);
// A fleet's metrics (SPEC section 10): the fleet's under those names, `landed`, and `uavs`, per UAV
// its steps, collisions, visited, energy, returned and reward.
py::dict fleet_metrics_dict(const FleetMetrics& metrics, const Field& field);

}  // namespace farlab::python
