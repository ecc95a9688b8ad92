#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "python/observed_episode.h"
#include "python/python_values.h"
#include "render/offscreen_renderer.h"

namespace farlab::python {

namespace py = pybind11;

// farlab.Env's C++ side: one episode on a field, Gymnasium's reset/step, the episode's actions
// kept for its trajectory and its picture.
class Env {
 public:
  Env(py::handle scenario, py::handle seed, int render_width, int render_height);

  // (observation, info); a new seed replaces the one given at construction. With `fire_seed` the
  // episode flies that realisation of the field's spreading fire (SPEC section 7), else the scenario's.
  py::tuple reset(py::handle seed, py::handle fire_seed);
  // (observation, reward, terminated, truncated, info) for an action 0..4 = N, E, S, W, L.
  py::tuple step(py::handle action);
  // The metrics of the episode so far.
  py::dict metrics() const { return metrics_dict(episode_.metrics(), *field_); }
  // The episode so far as a trajectory file holds it.
  py::object trajectory(const std::string& planner) const;
  // The scene figure of the episode so far, as farlab-headless render draws it: uint8 (height, width, 3).
  py::array_t<std::uint8_t> render();

  py::array_t<float> observation() const;
  const Field& field() const { return *field_; }
  const EpisodeState& state() const { return episode_.state(); }
  const std::vector<Action>& actions() const { return actions_; }
  std::uint64_t seed() const { return seed_; }
  int render_width() const { return render_width_; }
  int render_height() const { return render_height_; }

 private:
  std::shared_ptr<const Field> scenario_field_;
  std::shared_ptr<const Field> field_;  // the scenario's, or the realisation the episode flies
  ObservedEpisode episode_;
  std::vector<float> obs_;
  std::vector<Action> actions_;
  std::uint64_t seed_;
  int render_width_;
  int render_height_;
  std::unique_ptr<render::OffscreenRenderer> renderer_;  // made on the first render, then kept
};

}  // namespace farlab::python
