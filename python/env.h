#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstdint>
#include <memory>
#include <vector>

#include "python/episode_renderer.h"
#include "python/observed_episode.h"

namespace farlab::python {

namespace py = pybind11;

// farlab.Env's C++ side: one episode on a field, Gymnasium's reset/step, its picture.
class Env {
 public:
  Env(py::handle scenario, py::handle seed, py::handle render_mode, py::handle render_size);

  // (observation, info); a new seed replaces the one given at construction. With `fire_seed` the
  // episode flies that realisation of the field's spreading fire (SPEC section 7), else the scenario's.
  py::tuple reset(py::handle seed, py::handle fire_seed);
  // (observation, reward, terminated, truncated, info) for an action (action_argument).
  py::tuple step(py::handle action);
  // The episode so far as farlab-headless render draws it, or None without a render mode.
  py::object render() { return renderer_.render(*field_, actions()); }

  py::array_t<float> observation() const;
  const Field& field() const { return *field_; }
  const EpisodeState& state() const { return episode_.state(); }
  const std::vector<Action>& actions() const { return episode_.actions(); }
  Metrics metrics() const { return episode_.metrics(); }
  const EpisodeRenderer& renderer() const { return renderer_; }
  std::uint64_t seed() const { return seed_; }

 private:
  std::shared_ptr<const Field> scenario_field_;
  std::shared_ptr<const Field> field_;  // the scenario's, or the realisation the episode flies
  ObservedEpisode episode_;
  std::vector<float> obs_;
  std::uint64_t seed_;
  EpisodeRenderer renderer_;
};

}  // namespace farlab::python
