#pragma once

#include <pybind11/pybind11.h>

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string_view>

#include "sim/cell.h"
#include "sim/field.h"
#include "sim/metrics.h"
#include "sim/scenario.h"

namespace farlab::python {

namespace py = pybind11;

// A JSON document as Python values (dicts, lists, numbers, strings, None), through Python's json.
py::object to_python(const nlohmann::ordered_json& json);
// Python values as a JSON document; FileError naming `source` when they are not JSON.
nlohmann::json from_python(py::handle value, std::string_view source);

// True for a str or an os.PathLike.
bool is_path(py::handle value);
// A str or os.PathLike as a path; TypeError naming `what` for anything else.
std::filesystem::path path_argument(py::handle value, std::string_view what);
// A scenario given as a path to a scenario file or as a dict in the scenario format.
Scenario scenario_argument(py::handle value);

// A seed: an int in 0..2**64-1; ValueError or TypeError naming it `what` otherwise.
std::uint64_t seed_argument(py::handle value, std::string_view what = "seed");
// An optional seed: None or a seed.
std::optional<std::uint64_t> optional_seed_argument(py::handle value, std::string_view what = "seed");
// An action: an int (or NumPy integer) 0..4 = N, E, S, W, L; ValueError or TypeError otherwise.
Action action_argument(py::handle value);

// The metrics under the names a trajectory file of the field gives them (SPEC sections 3 and 7:
// `lost` and the visits per class on a dynamic field).
py::dict metrics_dict(const Metrics& metrics, const Field& field);

}  // namespace farlab::python
