#include <fmt/format.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "python/bindings.h"
#include "python/python_values.h"
#include "python/step_names.h"
#include "sim/dynamics_request.h"
#include "sim/fleet_record.h"
#include "sim/generation.h"
#include "sim/observation.h"
#include "sim/scenario_file.h"
#include "sim/trajectory_file.h"

namespace farlab::python {

namespace {

Trajectory trajectory_argument(py::handle value) {
  if (py::isinstance<py::dict>(value)) return trajectory_from_json(from_python(value, "trajectory"), "trajectory");
  return read_trajectory_file(path_argument(value, "trajectory"));
}

// generate's arguments, checked with farlab-headless generate's messages (its flags named as
// the arguments are here).
Scenario drawn_field(const std::optional<std::string>& preset_name, std::optional<int> pois,
                     const std::optional<std::pair<int, int>>& size, std::optional<int> fires,
                     std::optional<int> obstacles, std::uint64_t seed, const std::optional<std::string>& name) {
  if (!preset_name && !size) throw py::value_error("give preset=NAME or size=(WIDTH, HEIGHT)");
  if (preset_name) {
    const Preset* preset = find_preset(*preset_name);
    if (!preset) throw py::value_error(fmt::format("preset={}: unknown preset ({})", *preset_name, preset_names()));
    if (size || fires || obstacles)
      throw py::value_error("preset sets the size, fires and obstacles: drop size, fires and obstacles");
    const int rows_pois = pois.value_or(preset->configurations.front().pois);
    const auto row = find_configuration(*preset, rows_pois);
    if (!row)
      throw py::value_error(fmt::format("pois={}: {} has configurations with {} PoIs", rows_pois, *preset_name,
                                        preset_poi_counts(*preset)));
    Scenario s = generate_preset_scenario(*preset, *row, seed);
    if (name) s.name = *name;
    return s;
  }
  if (!pois) throw py::value_error("size needs pois");
  GenerationRequest r;
  r.width = size->first;
  r.height = size->second;
  r.counts = {*pois, fires.value_or(0), obstacles.value_or(0)};
  r.seed = seed;
  r.name = name.value_or("");
  return generate_scenario(r);
}

// The field of drawn_field with the fire `fire` asks for (SPEC section 7; its fire seed defaults to `seed`).
Scenario generate(const std::optional<std::string>& preset_name, std::optional<int> pois,
                  const std::optional<std::pair<int, int>>& size, std::optional<int> fires,
                  std::optional<int> obstacles, std::uint64_t seed, const std::optional<std::string>& name,
                  const DynamicsRequest& fire) {
  Scenario s = drawn_field(preset_name, pois, size, fires, obstacles, seed, name);
  try {
    s.dynamics = requested_dynamics(fire, seed);
  } catch (const BadDynamicsRequest& e) {
    throw py::value_error(e.what());
  }
  return s;
}

py::dict replay_dict(const Field& field, const EpisodeRecord& r) {
  py::list cells, rewards, events, parts;
  for (Cell c : r.cells) cells.append(py::make_tuple(c.x, c.y));
  for (const StepResult& s : r.results) {
    rewards.append(s.reward);
    events.append(event_name(s.event));
    parts.append(reward_part_name(s.part));
  }
  py::dict out;
  out["cells"] = cells;
  out["rewards"] = rewards;
  out["events"] = events;
  out["reward_parts"] = parts;
  out["metrics"] = metrics_dict(r.metrics, field);
  out["returned"] = r.final_state.end == EpisodeEnd::Landed;
  return out;
}

// The observation of every state of the record as sim's write_observation writes it: float32
// (steps + 1, observation_size), SPEC section 4's planes flattened, then the battery fraction.
py::array_t<float> record_observations(const Field& field, const EpisodeRecord& r) {
  const auto size = static_cast<std::size_t>(observation_size(field));
  py::array_t<float> out({r.states.size(), size});
  for (std::size_t k = 0; k < r.states.size(); ++k)
    write_observation(Present(field, r.states[k]), std::span<float>(out.mutable_data() + k * size, size));
  return out;
}

// A fleet's replay (SPEC section 10) as Python values: per joint step the K cells (the start
// first), the K rewards and events (None for a UAV done flying), then the fleet's metrics.
py::dict fleet_replay_dict(const Field& field, const FleetRecord& r) {
  const int k = r.size();
  py::list cells, rewards, events;
  for (const FleetState& s : r.states) {
    py::list step;
    for (int u = 0; u < k; ++u) {
      const Cell c = field.cell(s.uav(u).cell);
      step.append(py::make_tuple(c.x, c.y));
    }
    cells.append(step);
  }
  for (const FleetStepResult& s : r.results) {
    py::list reward, event;
    for (int u = 0; u < k; ++u) {
      reward.append(s.took_step(u) ? py::object(py::float_(s.uavs[u].reward)) : py::object(py::none()));
      event.append(s.took_step(u) ? py::reinterpret_borrow<py::object>(event_name(s.uavs[u].event))
                                  : py::object(py::none()));
    }
    rewards.append(reward);
    events.append(event);
  }
  py::dict out;
  out["cells"] = cells;
  out["rewards"] = rewards;
  out["events"] = events;
  out["metrics"] = fleet_metrics_dict(r.metrics, field);
  return out;
}

}  // namespace

// Every argument is a handle, checked by python_values.h's converters; the public signatures,
// defaults and documentation are farlab/files.py's.
void bind_files(py::module_& m) {
  m.def("read_scenario",
        [](py::handle path) { return to_python(scenario_to_json(read_scenario_file(path_argument(path, "path")))); });
  m.def("write_scenario", [](py::handle path, py::handle scenario) {
    write_scenario_file(path_argument(path, "path"), scenario_argument(scenario));
  });
  m.def("read_trajectory", [](py::handle path) {
    return to_python(trajectory_to_json(read_trajectory_file(path_argument(path, "path"))));
  });
  m.def("write_trajectory", [](py::handle path, py::handle trajectory) {
    write_trajectory_file(path_argument(path, "path"), trajectory_argument(trajectory));
  });
  m.def("check_trajectory", [](py::handle trajectory) {
    const Trajectory t = trajectory_argument(trajectory);
    return trajectory_disagreements(t, replay(Field(t.scenario), t.actions));
  });
  m.def("replay", [](py::handle scenario, py::handle actions, py::handle observations) {
    const Field field(scenario_argument(scenario));
    std::vector<Action> checked;
    action_sequence(actions, "actions", checked);
    const bool with_observations = bool_argument(observations, "observations");
    const EpisodeRecord record = replay(field, checked);
    py::dict out = replay_dict(field, record);
    if (with_observations) out["observations"] = record_observations(field, record);
    return out;
  });
  m.def("replay_fleet", [](py::handle scenario, py::handle actions, py::handle fleet) {
    const Field field(scenario_argument(scenario, fleet));
    const int k = field.fleet_size();
    if (!PyList_Check(actions.ptr()) && !PyTuple_Check(actions.ptr()) && !py::isinstance<py::array>(actions))
      throw py::type_error(fmt::format(
          "actions: expected a sequence of joint actions, {} per step (an int array of shape (steps, {})), got {}", k, k,
          type_name(actions)));
    std::vector<JointAction> joint;
    const py::list steps(py::reinterpret_borrow<py::object>(actions));
    for (std::size_t t = 0; t < steps.size(); ++t)
      joint.push_back(joint_action_argument(steps[t], fmt::format("actions[{}]", t), k));
    return fleet_replay_dict(field, replay_fleet(field, joint));
  });
  m.def("generate", [](py::handle preset, py::handle pois, py::handle size, py::handle fires, py::handle obstacles,
                       py::handle seed, py::handle name, py::handle dynamic, py::handle every, py::handle p_burn,
                       py::handle wind_to, py::handle wind_speed, py::handle fire_seed, py::handle flee) {
    const DynamicsRequest fire{bool_argument(dynamic, "dynamic"),
                               optional_argument<int>(every, "every"),
                               optional_argument<double>(p_burn, "p_burn"),
                               optional_argument<double>(wind_speed, "wind_speed"),
                               optional_argument<std::string>(wind_to, "wind_to"),
                               optional_argument<std::uint64_t>(fire_seed, "fire_seed"),
                               bool_argument(flee, "flee")};
    return to_python(scenario_to_json(
        generate(optional_argument<std::string>(preset, "preset"), optional_argument<int>(pois, "pois"),
                 optional_argument<std::pair<int, int>>(size, "size"), optional_argument<int>(fires, "fires"),
                 optional_argument<int>(obstacles, "obstacles"), seed_argument(seed),
                 optional_argument<std::string>(name, "name"), fire)));
  });
  m.def("presets", [] {
    py::dict out;
    for (const Preset& p : presets()) {
      py::list rows;
      for (const Configuration& c : p.configurations) rows.append(py::make_tuple(c.pois, c.fires, c.obstacles));
      out[py::str(std::string(p.name))] = py::dict(py::arg("side") = p.side, py::arg("configurations") = rows);
    }
    return out;
  });
}

}  // namespace farlab::python
