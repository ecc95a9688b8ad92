#include <fmt/format.h>
#include <pybind11/stl.h>

#include <memory>
#include <optional>
#include <stop_token>
#include <string>
#include <vector>

#include "planners/registry.h"
#include "planners/way_home_shield.h"
#include "python/bindings.h"
#include "python/env.h"
#include "python/python_values.h"
#include "sim/trajectory_file.h"

namespace farlab::python {

namespace {

// A value as --set NAME=VALUE writes it.
std::string value_text(py::handle value) {
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>() ? "true" : "false";
  return py::str(value);
}

const PlannerRegistry& registry() {
  static const PlannerRegistry r = [] {
    PlannerRegistry out;
    register_builtin_planners(out);
    return out;
  }();
  return r;
}

// The named planner's values: a preset's, then `values` (name -> value) set over them as --set does.
PlannerValues planner_values(py::handle name, py::handle preset, py::handle values) {
  PlannerValues out = registry().at(string_argument(name, "name")).values(string_argument(preset, "preset"));
  if (!py::isinstance<py::dict>(values))
    throw py::type_error(fmt::format("values: expected a dict of name -> value, got {}", type_name(values)));
  for (const auto& [key, value] : py::reinterpret_borrow<py::dict>(values))
    out.set(std::string(py::str(key)), value_text(value));
  return out;
}

// A planner of one scenario, trained from Python: training answers Ctrl-C (KeyboardInterrupt) by
// stopping at the end of an episode, keeping what it learned, and then raising.
class PythonPlanner {
 public:
  PythonPlanner(py::handle name, py::handle scenario, py::handle seed, py::handle preset, py::handle values)
      : field_(std::make_shared<const Field>(scenario_argument(scenario))),
        planner_(registry().make(field_, planner_values(name, preset, values), seed_argument(seed))) {}

  int train(py::handle episodes_given, py::handle seconds_given) {
    const int episodes = int_argument(episodes_given, "episodes", 0);
    const double seconds = real_argument(seconds_given, "seconds");
    if (!(seconds >= 0)) throw py::value_error(fmt::format("seconds: {} must not be negative", seconds));
    std::stop_source stop;
    bool interrupted = false;
    const std::size_t before = planner_->records().size();
    planner_->train(
        {episodes, seconds},
        [&](const TrainingProgress&) {
          if (!interrupted && PyErr_CheckSignals() != 0) {
            interrupted = true;
            stop.request_stop();
          }
        },
        stop.get_token());
    if (interrupted) throw py::error_already_set();
    return static_cast<int>(planner_->records().size() - before);
  }

  int act(py::handle given) const {
    if (!py::isinstance<Env>(given))
      throw py::type_error(fmt::format("env: expected a farlab.Env, got {}", type_name(given)));
    const Env& env = given.cast<const Env&>();
    if (env.field().scenario() != field_->scenario())
      throw py::value_error("act: the environment's scenario is not the one this planner was made for");
    // As every greedy flight does (greedy_episode): the policy through the planner's shield.
    const Present present(env.field(), env.state());
    return static_cast<int>(WayHomeShield(*planner_, env.field()).filter(present, planner_->act(present)).action);
  }

  std::vector<int> greedy() const {
    std::vector<int> out;
    for (Action a : greedy_actions(*planner_)) out.push_back(static_cast<int>(a));
    return out;
  }

  py::object trajectory() const {
    return to_python(
        trajectory_to_json(make_trajectory(*field_, std::string(planner_->name()), greedy_episode(*planner_))));
  }

  py::dict metrics() const { return metrics_dict(greedy_episode(*planner_).metrics, *field_); }
  py::object parameters() const { return to_python(planner_->values().to_json()); }
  std::string name() const { return std::string(planner_->name()); }
  int episodes_trained() const { return static_cast<int>(planner_->records().size()); }

 private:
  std::shared_ptr<const Field> field_;
  std::unique_ptr<Planner> planner_;
};

}  // namespace

// Every argument is a handle, checked by python_values.h's converters; the public signatures,
// defaults and documentation are farlab/planners.py's.
void bind_planners(py::module_& m) {
  m.def("planners", [] {
    py::list out;
    for (const PlannerInfo& p : registry().all()) {
      py::list presets;
      py::dict preset_descriptions;
      for (const PlannerPreset& preset : p.presets) {
        presets.append(preset.name);
        preset_descriptions[py::str(preset.name)] = preset.description;
      }
      out.append(py::dict(py::arg("name") = p.name, py::arg("description") = p.description,
                          py::arg("presets") = presets, py::arg("preset_descriptions") = preset_descriptions));
    }
    return out;
  });
  py::class_<PythonPlanner>(m, "Planner", "A planner of one scenario (farlab.Planner wraps this).")
      .def(py::init<py::handle, py::handle, py::handle, py::handle, py::handle>())
      .def_property_readonly("name", &PythonPlanner::name)
      .def_property_readonly("parameters", &PythonPlanner::parameters, "Every parameter and its value.")
      .def_property_readonly("episodes_trained", &PythonPlanner::episodes_trained)
      .def("_train", &PythonPlanner::train)
      .def("_act", &PythonPlanner::act)
      .def("_greedy_actions", &PythonPlanner::greedy)
      .def("_trajectory", &PythonPlanner::trajectory)
      .def("_metrics", &PythonPlanner::metrics);
}

}  // namespace farlab::python
