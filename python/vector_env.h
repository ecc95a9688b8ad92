#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "python/episode_renderer.h"
#include "python/flight_log.h"
#include "python/observed_episode.h"
#include "python/observed_fleet.h"
#include "sim/lockstep_episodes.h"

namespace farlab::python {

namespace py = pybind11;

// farlab.VectorEnv's C++ side: n episodes on one field, stepped together in one call by sim's
// lockstep stepper (sim/lockstep_episodes.h), each reset as soon as it ends (Gymnasium's same-step
// autoreset: the observation returned for an ended episode is its successor's first, the last one
// is in info["final_obs"], an object array as Gymnasium's own vector environments give it, holding
// an observation where the episode ended, else None). Without `copy` each call returns the same
// arrays, kept from step to step, read-only and overwritten by the next call; with it new ones
// (the observations written straight into theirs).
//
// On a fleet's field (SPEC section 10, fleet size K > 1) each episode is a fleet's, flown by the
// same stepper K actions per slot: a step takes (n, K) actions, the observations are (n, K, planes,
// height, width), the rewards the fleets', and info adds each UAV's reward and done flag, (n, K).
class VectorEnv {
 public:
  VectorEnv(py::handle scenario, py::handle n, py::handle seed, py::handle copy, py::handle render_mode,
            py::handle render_size, py::handle fleet);

  // (observations, info) of n new episodes.
  py::tuple reset(py::handle seed);
  // (observations, rewards, terminated, truncated, info) for one action per episode (action_sequence),
  // or per UAV of each fleet (joint_action_rows).
  py::tuple step(py::handle actions);
  // Per episode slot, the metrics of the last episode that ended there (None before the first).
  py::list metrics() const;

  // Slot i's episode: its state, actions and metrics, its observation and its picture (or None
  // without a render mode).
  const EpisodeState& state(int i) const { return episodes_.state(i); }
  const std::vector<Action>& actions(int i) const { return log(i).actions(); }
  Metrics metrics_of(int i) const { return log(i).metrics(state(i)); }
  py::array_t<float> observation(int i) const;
  py::object render(int i);
  // Slot i's fleet (null for lone UAVs), its log and its metrics.
  const FleetState* fleet_state(int i) const { return fleets_ ? &fleets_->state(i) : nullptr; }
  const FleetLog& fleet_log(int i) const { return fleet_logs_[static_cast<std::size_t>(i)]; }
  FleetMetrics fleet_metrics(int i) const { return fleet_log(i).metrics(*fleet_state(i)); }

  int size() const { return n_; }
  std::uint64_t seed() const { return seed_; }
  const Field& field() const { return *field_; }
  const EpisodeRenderer& renderer() const { return renderer_; }

 private:
  const FlightLog& log(int i) const { return logs_[static_cast<std::size_t>(i)]; }
  py::object out(const py::array& buffer) const;
  // The array a call's observations go into: a new one with copy, else the kept one.
  py::array_t<float> observations() const;
  // Every slot's first observation into `obs`.
  void write_starts(float* obs) const;
  // Starts a new episode in every slot, writing the first observations into `obs`.
  void restart_all(float* obs);
  py::tuple step_fleet(py::handle actions);

  std::shared_ptr<const Field> field_;
  std::vector<FlightLog> logs_;
  std::vector<std::optional<Metrics>> last_metrics_;
  std::uint64_t seed_;
  bool copy_;
  std::vector<py::ssize_t> obs_shape_;
  py::array_t<float> obs_;        // without copy: the observations, kept current
  std::vector<float> start_obs_;  // the first observation of every episode
  std::vector<float> final_obs_;  // the last observations of the episodes that ended on this step
  std::vector<int> ended_rows_;
  std::vector<Action> actions_;               // the call's actions, checked
  std::vector<int> from_cells_, from_ticks_;  // each slot's UAV cell and fire tick before the step
  py::object numpy_empty_, object_dtype_;
  py::array_t<double> reward_;
  py::array_t<bool> terminated_, truncated_, ended_;
  py::array_t<std::int8_t> event_, reward_part_;
  EpisodeRenderer renderer_;
  int n_;                      // checked after the other arguments
  int uavs_;                   // per episode: the fleet's size, 1 for a lone UAV
  LockstepEpisodes episodes_;  // a lone UAV's episodes; none on a fleet's field
  std::optional<LockstepFleets> fleets_;
  std::vector<FleetLog> fleet_logs_;
  std::vector<std::optional<FleetMetrics>> last_fleet_metrics_;
  py::array_t<double> uav_reward_;
  py::array_t<bool> uav_done_;
};

// One of a VectorEnv's episodes, as VectorEnv.call and get_attr reach it (episode_queries.h).
class VectorEnvSlot {
 public:
  VectorEnvSlot(VectorEnv& vector, int index);

  const Field& field() const { return vector_->field(); }
  const EpisodeState& state() const { return vector_->state(index_); }
  const std::vector<Action>& actions() const { return vector_->actions(index_); }
  Metrics metrics() const { return vector_->metrics_of(index_); }
  const FleetState* fleet_state() const { return vector_->fleet_state(index_); }
  const FleetLog& fleet_log() const { return vector_->fleet_log(index_); }
  FleetMetrics fleet_metrics() const { return vector_->fleet_metrics(index_); }
  py::array_t<float> observation() const { return vector_->observation(index_); }
  py::object render() { return vector_->render(index_); }
  const EpisodeRenderer& renderer() const { return vector_->renderer(); }

 private:
  VectorEnv* vector_;  // kept alive by the slot's Python object
  int index_;
};

}  // namespace farlab::python
