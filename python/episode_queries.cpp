#include "python/episode_queries.h"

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

}  // namespace farlab::python
