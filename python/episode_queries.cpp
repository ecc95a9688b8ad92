#include "python/episode_queries.h"

#include <fmt/format.h>

#include "sim/episode_record.h"
#include "sim/trajectory_file.h"

namespace farlab::python {

py::object visited_bits(const EpisodeState& state) {
  const auto& words = state.visited.words();  // PoI k is bit k % 64 of word k / 64
  py::object bits = py::int_(0);
  for (std::size_t i = words.size(); i-- > 0;)
    bits = (bits << py::int_(64)) | py::reinterpret_steal<py::object>(PyLong_FromUnsignedLongLong(words[i]));
  return bits;
}

py::object trajectory_object(const Field& field, const std::vector<Action>& actions, py::handle planner) {
  return to_python(
      trajectory_to_json(make_trajectory(field, string_argument(planner, "planner"), replay(field, actions))));
}

py::object fleet_trajectory_object(const Field& field, const std::vector<JointAction>& actions, py::handle planner) {
  return to_python(trajectory_to_json(
      make_trajectory(field, string_argument(planner, "planner"), replay_fleet(field, actions))));
}

py::list fleet_actions(const FleetLog& log, int size) {
  py::list out;
  for (std::size_t k = 0; k < log.actions().size(); ++k) {
    py::list joint;
    for (int u = 0; u < size; ++u)
      joint.append((log.flew()[k] >> u) & 1u ? py::object(py::int_(static_cast<int>(log.actions()[k][u])))
                                             : py::object(py::none()));
    out.append(joint);
  }
  return out;
}

}  // namespace farlab::python
