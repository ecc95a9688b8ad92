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

std::vector<Action> action_list(const std::vector<long>& actions) {
  std::vector<Action> out;
  out.reserve(actions.size());
  for (std::size_t i = 0; i < actions.size(); ++i) {
    if (actions[i] < 0 || actions[i] >= kActionCount)
      throw py::value_error(fmt::format("actions[{}]: {} is not an action (0..4 = N, E, S, W, L)", i, actions[i]));
    out.push_back(static_cast<Action>(actions[i]));
  }
  return out;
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
    write_observation(field, r.states[k], std::span<float>(out.mutable_data() + k * size, size));
  return out;
}

}  // namespace

void bind_files(py::module_& m) {
  m.def(
      "read_scenario",
      [](py::handle path) { return to_python(scenario_to_json(read_scenario_file(path_argument(path, "path")))); },
      py::arg("path"), "Reads and checks a scenario file; returns it as a dict in the scenario format.");
  m.def(
      "write_scenario",
      [](py::handle path, py::handle scenario) {
        write_scenario_file(path_argument(path, "path"), scenario_argument(scenario));
      },
      py::arg("path"), py::arg("scenario"), "Checks a scenario (dict or path) and writes it atomically.");
  m.def(
      "read_trajectory",
      [](py::handle path) { return to_python(trajectory_to_json(read_trajectory_file(path_argument(path, "path")))); },
      py::arg("path"), "Reads and checks a trajectory file; returns it as a dict in the trajectory format.");
  m.def(
      "write_trajectory",
      [](py::handle path, py::handle trajectory) {
        write_trajectory_file(path_argument(path, "path"), trajectory_argument(trajectory));
      },
      py::arg("path"), py::arg("trajectory"), "Checks a trajectory (dict or path) and writes it atomically.");
  m.def(
      "check_trajectory",
      [](py::handle trajectory) {
        const Trajectory t = trajectory_argument(trajectory);
        return trajectory_disagreements(t, replay(Field(t.scenario), t.actions));
      },
      py::arg("trajectory"),
      "Replays a trajectory (dict or path) on its scenario, as farlab-headless evaluate does; returns where its "
      "cells and metrics disagree with the replay, one line each (empty: it checks out).");
  m.def(
      "replay",
      [](py::handle scenario, const std::vector<long>& actions, bool observations) {
        const Field field(scenario_argument(scenario));
        const EpisodeRecord record = replay(field, action_list(actions));
        py::dict out = replay_dict(field, record);
        if (observations) out["observations"] = record_observations(field, record);
        return out;
      },
      py::arg("scenario"), py::arg("actions"), py::kw_only(), py::arg("observations") = false,
      "Replays actions 0..4 from the start by the sim in C++ (stopping where the episode ends): the cells, each "
      "step's reward, event and reward part, and the metrics; with observations=True also the observation of "
      "every state as sim writes it, float32 (steps + 1, 7 * width * height + 1): the planes, then the battery.");
  m.def(
      "generate",
      [](const std::optional<std::string>& preset, std::optional<int> pois,
         const std::optional<std::pair<int, int>>& size, std::optional<int> fires, std::optional<int> obstacles,
         std::uint64_t seed, const std::optional<std::string>& name, bool dynamic, std::optional<int> every,
         std::optional<double> p_burn, std::optional<std::string> wind_to, std::optional<double> wind_speed,
         std::optional<std::uint64_t> fire_seed, bool flee) {
        const DynamicsRequest fire{dynamic, every, p_burn, wind_speed, std::move(wind_to), fire_seed, flee};
        return to_python(scenario_to_json(generate(preset, pois, size, fires, obstacles, seed, name, fire)));
      },
      py::kw_only(), py::arg("preset") = py::none(), py::arg("pois") = py::none(), py::arg("size") = py::none(),
      py::arg("fires") = py::none(), py::arg("obstacles") = py::none(), py::arg("seed") = 0,
      py::arg("name") = py::none(), py::arg("dynamic") = false, py::arg("every") = py::none(),
      py::arg("p_burn") = py::none(), py::arg("wind_to") = py::none(), py::arg("wind_speed") = py::none(),
      py::arg("fire_seed") = py::none(), py::arg("flee") = false,
      "Draws a random scenario from a seed (SPEC section 1), as farlab-headless generate: a preset's row "
      "(preset='forest8', pois=16) or any size (size=(10, 7), pois=5, fires=3, obstacles=2). Any of dynamic=True, "
      "every, p_burn, wind_to ('N', 'NE', ...), wind_speed, fire_seed (default: seed) or flee=True makes the fire "
      "spread (SPEC section 7), as generate's --dynamic, --every, --p-burn, ... do.");
  m.def(
      "presets",
      [] {
        py::dict out;
        for (const Preset& p : presets()) {
          py::list rows;
          for (const Configuration& c : p.configurations) rows.append(py::make_tuple(c.pois, c.fires, c.obstacles));
          out[py::str(std::string(p.name))] = py::dict(py::arg("side") = p.side, py::arg("configurations") = rows);
        }
        return out;
      },
      "The paper's presets: side and (PoIs, fires, obstacles) rows, hardest first.");
}

}  // namespace farlab::python
