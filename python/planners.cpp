#include <fmt/format.h>
#include <pybind11/stl.h>

#include <memory>
#include <optional>
#include <stop_token>
#include <string>
#include <vector>

#include "planners/registry.h"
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
PlannerValues planner_values(const std::string& name, const std::string& preset, const py::dict& values) {
  PlannerValues out = registry().at(name).values(preset);
  for (const auto& [key, value] : values) out.set(std::string(py::str(key)), value_text(value));
  return out;
}

// A planner of one scenario, trained from Python: training answers Ctrl-C (KeyboardInterrupt) by
// stopping at the end of an episode, keeping what it learned, and then raising.
class PythonPlanner {
 public:
  PythonPlanner(const std::string& name, py::handle scenario, std::uint64_t seed, const std::string& preset,
                const py::dict& values)
      : field_(std::make_shared<const Field>(scenario_argument(scenario))),
        planner_(registry().make(field_, planner_values(name, preset, values), seed)) {}

  int train(int episodes, double seconds) {
    if (episodes < 0) throw py::value_error(fmt::format("episodes: {} must not be negative", episodes));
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

  int act(const Env& env) const {
    if (env.field().scenario() != field_->scenario())
      throw py::value_error("act: the environment's scenario is not the one this planner was made for");
    return static_cast<int>(planner_->act(env.state()));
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

void bind_planners(py::module_& m) {
  m.def(
      "planners",
      [] {
        py::list out;
        for (const PlannerInfo& p : registry().all()) {
          py::list presets;
          for (const PlannerPreset& preset : p.presets) presets.append(preset.name);
          out.append(
              py::dict(py::arg("name") = p.name, py::arg("description") = p.description, py::arg("presets") = presets));
        }
        return out;
      },
      "The planners by name, with their presets (the first is the default).");
  py::class_<PythonPlanner>(m, "Planner", "A planner of one scenario, made by name (see planners()).")
      .def(py::init<const std::string&, py::handle, std::uint64_t, const std::string&, const py::dict&>(),
           py::arg("name"), py::arg("scenario"), py::arg("seed") = 0, py::arg("preset") = "",
           py::arg("values") = py::dict(),
           "The named planner with a preset's values (\"\": its default) and `values` (name -> value) set over "
           "them, each checked by its range as --set NAME=VALUE is.")
      .def_property_readonly("name", &PythonPlanner::name)
      .def_property_readonly("parameters", &PythonPlanner::parameters, "Every parameter and its value.")
      .def_property_readonly("episodes_trained", &PythonPlanner::episodes_trained)
      .def("train", &PythonPlanner::train, py::arg("episodes") = 0, py::arg("seconds") = 0.0,
           "Trains for a budget (0 episodes: the preset's; 0 seconds: no limit); returns the episodes trained. "
           "May be called again to go on training.")
      .def("act", &PythonPlanner::act, py::arg("env"), "The greedy action in the environment's current state.")
      .def("greedy_actions", &PythonPlanner::greedy, "The actions of the greedy episode from the start.")
      .def("trajectory", &PythonPlanner::trajectory, "The greedy episode as a trajectory file holds it.")
      .def("metrics", &PythonPlanner::metrics, "The metrics of the greedy episode.");
}

}  // namespace farlab::python
