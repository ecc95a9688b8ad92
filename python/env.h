#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "python/episode_renderer.h"
#include "python/observed_episode.h"
#include "python/observed_fleet.h"

namespace farlab::python {

namespace py = pybind11;

// farlab.Env's C++ side: one episode on a field, Gymnasium's reset/step, its picture. On a fleet's
// field (SPEC section 10, fleet size K > 1) the episode is the fleet's: a step takes K actions and
// the observation is K UAVs' (K, planes, height, width).
class Env {
 public:
  Env(py::handle scenario, py::handle seed, py::handle render_mode, py::handle render_size, py::handle fleet);

  // (observation, info); a new seed replaces the one given at construction. With `fire_seed` the
  // episode flies that realisation of the field's spreading fire (SPEC section 7), else the scenario's.
  py::tuple reset(py::handle seed, py::handle fire_seed);
  // (observation, reward, terminated, truncated, info) for an action (action_argument), or a
  // fleet's K (joint_action_argument): then the reward is the fleet's and info holds each UAV's
  // event, reward part (None where it did not fly), reward and done flag.
  py::tuple step(py::handle action);
  // The episode so far as farlab-headless render draws it, or None without a render mode.
  py::object render();

  py::array_t<float> observation() const;
  const Field& field() const { return *field_; }
  const EpisodeState& state() const { return episode_.state(); }
  // The fleet's episode (SPEC section 10), or null for a lone UAV's; its log and metrics.
  const FleetState* fleet_state() const { return fleet_ ? &fleet_->state() : nullptr; }
  const FleetLog& fleet_log() const { return fleet_->log(); }
  FleetMetrics fleet_metrics() const { return fleet_->metrics(); }
  const std::vector<Action>& actions() const { return episode_.actions(); }
  Metrics metrics() const { return episode_.metrics(); }
  const EpisodeRenderer& renderer() const { return renderer_; }
  std::uint64_t seed() const { return seed_; }

 private:
  std::shared_ptr<const Field> scenario_field_;
  std::shared_ptr<const Field> field_;  // the scenario's, or the realisation the episode flies
  ObservedEpisode episode_;
  std::optional<ObservedFleet> fleet_;
  std::vector<float> obs_;
  std::uint64_t seed_;
  EpisodeRenderer renderer_;

  py::tuple step_fleet(py::handle action);
};

}  // namespace farlab::python
