#include "python/env.h"

#include <cstring>

#include "python/episode_queries.h"
#include "python/python_values.h"
#include "python/step_names.h"
#include "sim/fire_realisation.h"

namespace farlab::python {

Env::Env(py::handle scenario, py::handle seed, py::handle render_mode, py::handle render_size, py::handle fleet)
    : scenario_field_(std::make_shared<const Field>(scenario_argument(scenario, fleet))),
      field_(scenario_field_),
      episode_(*field_),
      obs_(static_cast<std::size_t>(observation_floats(*field_) * field_->fleet_size())),
      seed_(seed_argument(seed)),
      renderer_(render_mode, render_size) {
  if (field_->fleet_size() > 1) {
    fleet_.emplace(*field_);
    fleet_->reset(*field_, obs_);
  } else {
    episode_.reset(*field_, obs_);
  }
}

py::array_t<float> Env::observation() const {
  py::array_t<float> out = fleet_
                               ? py::array_t<float>({field_->fleet_size(), kPlanes, field_->height(), field_->width()})
                               : py::array_t<float>({kPlanes, field_->height(), field_->width()});
  std::memcpy(out.mutable_data(), obs_.data(), obs_.size() * sizeof(float));
  return out;
}

py::object Env::render() {
  if (fleet_) return renderer_.render(*field_, fleet_->log().actions());
  return renderer_.render(*field_, actions());
}

py::tuple Env::reset(py::handle seed, py::handle fire_seed) {
  const auto realisation = optional_argument<std::uint64_t>(fire_seed, "options['fire_seed']");
  if (realisation && !scenario_field_->dynamic())
    throw py::value_error("options['fire_seed']: the field's fire does not spread (its scenario has no dynamics)");
  if (const auto given = optional_argument<std::uint64_t>(seed, "seed")) seed_ = *given;
  field_ =
      realisation ? std::make_shared<const Field>(fire_realisation(*scenario_field_, *realisation)) : scenario_field_;
  if (fleet_)
    fleet_->reset(*field_, obs_);
  else
    episode_.reset(*field_, obs_);
  return py::make_tuple(observation(), py::dict());
}

py::tuple Env::step(py::handle action) {
  if (fleet_) return step_fleet(action);
  const Action a = action_argument(action);
  if (episode_.state().done()) throw std::runtime_error("step: the episode has ended: call reset() first");
  const StepResult r = episode_.step(*field_, a, obs_);
  py::dict info;
  info[event_key()] = event_name(r.event);
  info[reward_part_key()] = reward_part_name(r.part);
  return py::make_tuple(observation(), r.reward, terminated(r.end), truncated(r.end), std::move(info));
}

}  // namespace farlab::python

namespace farlab::python {

py::tuple Env::step_fleet(py::handle action) {
  const int k = field_->fleet_size();
  const JointAction actions = joint_action_argument(action, "action", k);
  if (fleet_->state().done()) throw std::runtime_error("step: the episode has ended: call reset() first");
  const FleetStepResult r = fleet_->step(*field_, actions, obs_);
  const FleetState& after = fleet_->state();
  py::list events, parts;
  py::array_t<double> rewards(k);
  py::array_t<bool> done(k);
  for (int u = 0; u < k; ++u) {
    const bool flew = r.took_step(u);
    if (flew) {
      events.append(event_name(r.uavs[u].event));
      parts.append(reward_part_name(r.uavs[u].part));
    } else {
      events.append(py::none());
      parts.append(py::none());
    }
    rewards.mutable_at(u) = flew ? r.uavs[u].reward : 0.0;
    done.mutable_at(u) = !after.uav(u).flying();
  }
  py::dict info;
  info[event_key()] = events;
  info[reward_part_key()] = parts;
  info["uav_rewards"] = rewards;
  info["uav_done"] = done;
  return py::make_tuple(observation(), r.reward(), fleet_terminated(after), fleet_truncated(after), std::move(info));
}

}  // namespace farlab::python
