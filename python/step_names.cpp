#include "python/step_names.h"

namespace farlab::python {

namespace {

// Each table is made on first use and never released: the module lives until the interpreter
// ends, and releasing them from a static destructor after that would touch a finalised interpreter.
template <std::size_t N>
std::array<PyObject*, N> intern_all(const std::array<const char*, N>& names) {
  std::array<PyObject*, N> out{};
  for (std::size_t i = 0; i < N; ++i) out[i] = PyUnicode_InternFromString(names[i]);
  return out;
}

constexpr std::array<const char*, 2> kInfoKeys = {"event", "reward_part"};

const std::array<PyObject*, 2>& info_keys() {
  static const auto keys = intern_all(kInfoKeys);
  return keys;
}

}  // namespace

py::handle event_name(StepEvent event) {
  static const auto names = intern_all(kEventNames);
  return names[static_cast<std::size_t>(event)];
}

py::handle reward_part_name(RewardPart part) {
  static const auto names = intern_all(kRewardPartNames);
  return names[static_cast<std::size_t>(part)];
}

py::handle event_key() { return info_keys()[0]; }
py::handle reward_part_key() { return info_keys()[1]; }

}  // namespace farlab::python
