#include "python/env.h"

#include <cstring>

#include "python/python_values.h"
#include "python/step_names.h"
#include "sim/fire_realisation.h"

namespace farlab::python {

Env::Env(py::handle scenario, py::handle seed, py::handle render_mode, py::handle render_size)
    : scenario_field_(std::make_shared<const Field>(scenario_argument(scenario))),
      field_(scenario_field_),
      episode_(*field_),
      obs_(static_cast<std::size_t>(observation_floats(*field_))),
      seed_(seed_argument(seed)),
      renderer_(render_mode, render_size) {
  episode_.reset(*field_, obs_);
}

py::array_t<float> Env::observation() const {
  py::array_t<float> out({kPlanes, field_->height(), field_->width()});
  std::memcpy(out.mutable_data(), obs_.data(), obs_.size() * sizeof(float));
  return out;
}

py::tuple Env::reset(py::handle seed, py::handle fire_seed) {
  const auto realisation = optional_argument<std::uint64_t>(fire_seed, "options['fire_seed']");
  if (realisation && !scenario_field_->dynamic())
    throw py::value_error("options['fire_seed']: the field's fire does not spread (its scenario has no dynamics)");
  if (const auto given = optional_argument<std::uint64_t>(seed, "seed")) seed_ = *given;
  field_ =
      realisation ? std::make_shared<const Field>(fire_realisation(*scenario_field_, *realisation)) : scenario_field_;
  episode_.reset(*field_, obs_);
  return py::make_tuple(observation(), py::dict());
}

py::tuple Env::step(py::handle action) {
  const Action a = action_argument(action);
  if (episode_.state().done()) throw std::runtime_error("step: the episode has ended: call reset() first");
  const StepResult r = episode_.step(*field_, a, obs_);
  py::dict info;
  info[event_key()] = event_name(r.event);
  info[reward_part_key()] = reward_part_name(r.part);
  return py::make_tuple(observation(), r.reward, terminated(r.end), truncated(r.end), std::move(info));
}

}  // namespace farlab::python
