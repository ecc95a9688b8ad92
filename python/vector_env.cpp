#include "python/vector_env.h"

#include <fmt/format.h>

#include "python/episode_queries.h"
#include "python/python_values.h"
#include "python/step_names.h"

namespace farlab::python {

namespace {

template <typename T>
py::array_t<T> read_only_buffer(std::vector<py::ssize_t> shape) {
  py::array_t<T> a(shape);
  a.attr("flags").attr("writeable") = false;  // written through data pointers only
  return a;
}

// The buffer's data for writing: the arrays are read-only to Python only.
template <typename T>
T* writable(py::array_t<T>& buffer) {
  return const_cast<T*>(buffer.data());
}

}  // namespace

VectorEnv::VectorEnv(py::handle scenario, py::handle given_n, py::handle seed, py::handle copy, py::handle render_mode,
                     py::handle render_size, py::handle fleet)
    : field_(std::make_shared<const Field>(scenario_argument(scenario, fleet))),
      seed_(seed_argument(seed)),
      copy_(bool_argument(copy, "copy")),
      renderer_(render_mode, render_size),
      n_(int_argument(given_n, "n", 1, 1 << 20)),
      uavs_(field_->fleet_size()),
      episodes_(uavs_ > 1 ? 0 : n_, [field = field_](std::uint64_t) { return field; }) {
  const int n = size();
  // Per episode a row of observations and codes; a fleet's episode a row per UAV.
  const std::vector<py::ssize_t> rows = uavs_ > 1 ? std::vector<py::ssize_t>{n, uavs_} : std::vector<py::ssize_t>{n};
  obs_shape_ = rows;
  obs_shape_.insert(obs_shape_.end(), {kPlanes, field_->height(), field_->width()});
  if (!copy_) obs_ = read_only_buffer<float>(obs_shape_);
  final_obs_.resize(static_cast<std::size_t>(n) * uavs_ * observation_floats(*field_));
  numpy_empty_ = py::module_::import("numpy").attr("empty");  // an object array of None
  object_dtype_ = py::dtype("O");
  reward_ = read_only_buffer<double>({n});
  terminated_ = read_only_buffer<bool>({n});
  truncated_ = read_only_buffer<bool>({n});
  ended_ = read_only_buffer<bool>({n});
  event_ = read_only_buffer<std::int8_t>(rows);
  reward_part_ = read_only_buffer<std::int8_t>(rows);
  if (uavs_ > 1) {
    fleets_.emplace(n, [field = field_](std::uint64_t) { return field; });
    fleet_logs_.assign(static_cast<std::size_t>(n), FleetLog(*field_));
    last_fleet_metrics_.resize(static_cast<std::size_t>(n));
    uav_reward_ = read_only_buffer<double>(rows);
    uav_done_ = read_only_buffer<bool>(rows);
  } else {
    logs_.assign(static_cast<std::size_t>(n), FlightLog(*field_));
    last_metrics_.resize(static_cast<std::size_t>(n));
    from_cells_.resize(static_cast<std::size_t>(n));
    from_ticks_.resize(static_cast<std::size_t>(n));
  }
  start_obs_.resize(static_cast<std::size_t>(observation_floats(*field_)));
  write_planes(*field_, start_episode(*field_), start_obs_);
  if (!copy_) write_starts(writable(obs_));
}

void VectorEnv::write_starts(float* obs) const {
  // A fleet's UAVs all start on the base: each sees the lone UAV's start.
  for (int i = 0; i < size() * uavs_; ++i) std::copy(start_obs_.begin(), start_obs_.end(), obs + start_obs_.size() * i);
}

void VectorEnv::restart_all(float* obs) {
  if (fleets_) {
    fleets_->restart();
    for (FleetLog& log : fleet_logs_) log.restart(*field_);
  } else {
    episodes_.restart();
    for (FlightLog& log : logs_) log.restart(*field_);
  }
  write_starts(obs);
}

py::array_t<float> VectorEnv::observations() const { return copy_ ? py::array_t<float>(obs_shape_) : obs_; }

py::object VectorEnv::out(const py::array& buffer) const {
  if (!copy_) return buffer;
  return py::array(buffer.dtype(), std::vector<py::ssize_t>(buffer.shape(), buffer.shape() + buffer.ndim()),
                   buffer.data());
}

py::array_t<float> VectorEnv::observation(int i) const {
  if (const FleetState* fleet = fleet_state(i)) {
    py::array_t<float> out({uavs_, kPlanes, field_->height(), field_->width()});
    observe_fleet(*field_, *fleet, start_obs_, std::span<float>(out.mutable_data(), start_obs_.size() * uavs_));
    return out;
  }
  py::array_t<float> out({kPlanes, field_->height(), field_->width()});
  observe(*field_, state(i), start_obs_, std::span<float>(out.mutable_data(), start_obs_.size()));
  return out;
}

py::object VectorEnv::render(int i) {
  if (fleets_) return renderer_.render(*field_, fleet_log(i).actions());
  return renderer_.render(*field_, actions(i));
}

py::tuple VectorEnv::reset(py::handle seed) {
  if (const auto given = optional_argument<std::uint64_t>(seed, "seed")) seed_ = *given;
  py::array_t<float> obs = observations();
  restart_all(writable(obs));
  return py::make_tuple(obs, py::dict());
}

py::tuple VectorEnv::step(py::handle actions) {
  if (fleets_) return step_fleet(actions);
  const int n = size();
  action_sequence(actions, "actions", actions_);  // all checked before any episode moves
  if (actions_.size() != static_cast<std::size_t>(n))
    throw py::value_error(fmt::format("actions: expected {} actions, one per environment, got {}", n, actions_.size()));
  const std::size_t floats = start_obs_.size();
  // Without copy, the kept observations are updated in place, a few cells each. With copy, each
  // call's are a new array, written from each episode's state (observe) rather than
  // copied from kept ones: half the memory traffic.
  py::array_t<float> observations = this->observations();
  float* obs = writable(observations);
  double* reward = writable(reward_);
  bool* term = writable(terminated_);
  bool* trunc = writable(truncated_);
  bool* ended = writable(ended_);
  std::int8_t* event = writable(event_);
  std::int8_t* part = writable(reward_part_);
  ended_rows_.clear();
  {
    py::gil_scoped_release release;
    for (int i = 0; i < n; ++i) {
      from_cells_[i] = state(i).cell;
      from_ticks_[i] = state(i).tick;
    }
    episodes_.step(actions_);
    for (int i = 0; i < n; ++i) {
      const std::span<float> row(obs + floats * i, floats);
      const StepResult& r = episodes_.last(i);
      const EpisodeState& after = r.done() ? episodes_.ended_present(i).state() : state(i);
      FlightLog& log = logs_[static_cast<std::size_t>(i)];
      log.record(actions_[static_cast<std::size_t>(i)], after, r);
      if (!copy_) update_planes(*field_, from_cells_[i], from_ticks_[i], after, r, row);
      reward[i] = r.reward;
      term[i] = terminated(r.end);
      trunc[i] = truncated(r.end);
      ended[i] = r.done();
      event[i] = static_cast<std::int8_t>(r.event);
      part[i] = static_cast<std::int8_t>(r.part);
      if (r.done()) {
        ended_rows_.push_back(i);
        const std::span<float> last(final_obs_.data() + floats * i, floats);
        if (copy_)
          observe(*field_, after, start_obs_, last);
        else
          std::copy(row.begin(), row.end(), last.begin());
        last_metrics_[i] = log.metrics(after);
        log.restart(*field_);
        std::copy(start_obs_.begin(), start_obs_.end(), row.begin());
      } else if (copy_) {
        observe(*field_, after, start_obs_, row);
      }
    }
  }
  py::dict info;
  info[event_key()] = out(event_);
  info[reward_part_key()] = out(reward_part_);
  if (!ended_rows_.empty()) {
    py::object final_obs = numpy_empty_(n, object_dtype_);
    for (int i : ended_rows_) {
      py::array_t<float> last({kPlanes, field_->height(), field_->width()});
      std::copy_n(final_obs_.begin() + static_cast<std::ptrdiff_t>(floats * i), floats, last.mutable_data());
      final_obs[py::int_(i)] = last;
    }
    info["final_obs"] = final_obs;
    info["_final_obs"] = out(ended_);
  }
  return py::make_tuple(observations, out(reward_), out(terminated_), out(truncated_), std::move(info));
}

py::tuple VectorEnv::step_fleet(py::handle actions) {
  const int n = size(), k = uavs_;
  joint_action_rows(actions, "actions", n, k, actions_);  // all checked before any episode moves
  const std::size_t floats = start_obs_.size(), row_floats = floats * k;
  py::array_t<float> observations = this->observations();
  float* obs = writable(observations);
  double* reward = writable(reward_);
  bool* term = writable(terminated_);
  bool* trunc = writable(truncated_);
  bool* ended = writable(ended_);
  std::int8_t* event = writable(event_);
  std::int8_t* part = writable(reward_part_);
  double* uav_reward = writable(uav_reward_);
  bool* uav_done = writable(uav_done_);
  ended_rows_.clear();
  {
    py::gil_scoped_release release;
    fleets_->step(actions_);
    for (int i = 0; i < n; ++i) {
      const bool done = fleets_->ended(i);
      const FleetState& after = done ? fleets_->ended_state(i) : fleets_->state(i);
      const FleetStepResult& r = fleets_->last(i);
      FleetLog& log = fleet_logs_[static_cast<std::size_t>(i)];
      JointAction joint{};
      std::copy_n(actions_.begin() + static_cast<std::ptrdiff_t>(i) * k, k, joint.begin());
      log.record(joint, after, r);
      reward[i] = r.reward();
      term[i] = fleet_terminated(after);
      trunc[i] = fleet_truncated(after);
      ended[i] = done;
      for (int u = 0; u < k; ++u) {
        const int at = i * k + u;
        const bool flew = r.took_step(u);
        event[at] = flew ? static_cast<std::int8_t>(r.uavs[u].event) : std::int8_t{-1};
        part[at] = flew ? static_cast<std::int8_t>(r.uavs[u].part) : std::int8_t{-1};
        uav_reward[at] = flew ? r.uavs[u].reward : 0.0;
        uav_done[at] = !after.uav(u).flying();
      }
      const std::span<float> row(obs + row_floats * i, row_floats);
      if (done) {
        ended_rows_.push_back(i);
        observe_fleet(*field_, after, start_obs_, std::span<float>(final_obs_.data() + row_floats * i, row_floats));
        last_fleet_metrics_[i] = log.metrics(after);
        log.restart(*field_);
        for (int u = 0; u < k; ++u) std::copy(start_obs_.begin(), start_obs_.end(), row.begin() + floats * u);
      } else {
        observe_fleet(*field_, after, start_obs_, row);
      }
    }
  }
  py::dict info;
  info[event_key()] = out(event_);
  info[reward_part_key()] = out(reward_part_);
  info["uav_rewards"] = out(uav_reward_);
  info["uav_done"] = out(uav_done_);
  if (!ended_rows_.empty()) {
    py::object final_obs = numpy_empty_(n, object_dtype_);
    for (int i : ended_rows_) {
      py::array_t<float> last({k, kPlanes, field_->height(), field_->width()});
      std::copy_n(final_obs_.begin() + static_cast<std::ptrdiff_t>(row_floats * i), row_floats, last.mutable_data());
      final_obs[py::int_(i)] = last;
    }
    info["final_obs"] = final_obs;
    info["_final_obs"] = out(ended_);
  }
  return py::make_tuple(observations, out(reward_), out(terminated_), out(truncated_), std::move(info));
}

py::list VectorEnv::metrics() const {
  py::list out;
  for (const auto& m : last_fleet_metrics_) out.append(m ? py::object(fleet_metrics_dict(*m, *field_)) : py::none());
  for (const auto& m : last_metrics_) out.append(m ? py::object(metrics_dict(*m, *field_)) : py::none());
  return out;
}

VectorEnvSlot::VectorEnvSlot(VectorEnv& vector, int index) : vector_(&vector), index_(index) {
  if (index < 0 || index >= vector.size())
    throw py::index_error(fmt::format("index: {} is outside 0..{}", index, vector.size() - 1));
}

}  // namespace farlab::python
