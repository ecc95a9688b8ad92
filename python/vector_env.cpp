#include "python/vector_env.h"

#include <fmt/format.h>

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
                     py::handle render_size)
    : field_(std::make_shared<const Field>(scenario_argument(scenario))),
      seed_(seed_argument(seed)),
      copy_(bool_argument(copy, "copy")),
      renderer_(render_mode, render_size),
      episodes_(int_argument(given_n, "n", 1, 1 << 20), [field = field_](std::uint64_t) { return field; }) {
  const int n = size();
  obs_shape_ = {n, kPlanes, field_->height(), field_->width()};
  if (!copy_) obs_ = read_only_buffer<float>(obs_shape_);
  final_obs_.resize(static_cast<std::size_t>(n) * observation_floats(*field_));
  numpy_empty_ = py::module_::import("numpy").attr("empty");  // an object array of None
  object_dtype_ = py::dtype("O");
  reward_ = read_only_buffer<double>({n});
  terminated_ = read_only_buffer<bool>({n});
  truncated_ = read_only_buffer<bool>({n});
  ended_ = read_only_buffer<bool>({n});
  event_ = read_only_buffer<std::int8_t>({n});
  reward_part_ = read_only_buffer<std::int8_t>({n});
  logs_.assign(static_cast<std::size_t>(n), FlightLog(*field_));
  last_metrics_.resize(static_cast<std::size_t>(n));
  from_cells_.resize(static_cast<std::size_t>(n));
  from_ticks_.resize(static_cast<std::size_t>(n));
  start_obs_.resize(final_obs_.size() / n);
  write_planes(*field_, start_episode(*field_), start_obs_);
  if (!copy_) write_starts(writable(obs_));
}

void VectorEnv::write_starts(float* obs) const {
  for (int i = 0; i < size(); ++i) std::copy(start_obs_.begin(), start_obs_.end(), obs + start_obs_.size() * i);
}

void VectorEnv::restart_all(float* obs) {
  episodes_.restart();
  for (FlightLog& log : logs_) log.restart(*field_);
  write_starts(obs);
}

py::array_t<float> VectorEnv::observations() const { return copy_ ? py::array_t<float>(obs_shape_) : obs_; }

py::object VectorEnv::out(const py::array& buffer) const {
  if (!copy_) return buffer;
  return py::array(buffer.dtype(), std::vector<py::ssize_t>(buffer.shape(), buffer.shape() + buffer.ndim()),
                   buffer.data());
}

py::array_t<float> VectorEnv::observation(int i) const {
  py::array_t<float> out({kPlanes, field_->height(), field_->width()});
  observe(*field_, state(i), start_obs_, std::span<float>(out.mutable_data(), start_obs_.size()));
  return out;
}

py::tuple VectorEnv::reset(py::handle seed) {
  if (const auto given = optional_argument<std::uint64_t>(seed, "seed")) seed_ = *given;
  py::array_t<float> obs = observations();
  restart_all(writable(obs));
  return py::make_tuple(obs, py::dict());
}

py::tuple VectorEnv::step(py::handle actions) {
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

py::list VectorEnv::metrics() const {
  py::list out;
  for (const auto& m : last_metrics_) out.append(m ? py::object(metrics_dict(*m, *field_)) : py::none());
  return out;
}

VectorEnvSlot::VectorEnvSlot(VectorEnv& vector, int index) : vector_(&vector), index_(index) {
  if (index < 0 || index >= vector.size())
    throw py::index_error(fmt::format("index: {} is outside 0..{}", index, vector.size() - 1));
}

}  // namespace farlab::python
