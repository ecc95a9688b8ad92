#pragma once

#include <pybind11/pybind11.h>

#include <array>

#include "sim/episode.h"

namespace farlab::python {

namespace py = pybind11;

// What a step did and the reward part it earned, as Python sees them (farlab.EVENTS and
// farlab.REWARD_PARTS, in the order of StepEvent and RewardPart: the codes VectorEnv returns).
inline constexpr std::array<const char*, 6> kEventNames = {"blind", "out_of_field", "collision",
                                                           "visit", "landed",       "hover"};
inline constexpr std::array<const char*, 4> kRewardPartNames = {"end", "poi", "col", "pow"};

// Interned Python strings of the names and of info's keys, made once: a step builds its info
// dict without making a string.
py::handle event_name(StepEvent event);
py::handle reward_part_name(RewardPart part);
py::handle event_key();
py::handle reward_part_key();

// Ended by the episode itself (landing, empty battery, a collision that ends it), not by the step cap.
inline bool terminated(EpisodeEnd end) { return end != EpisodeEnd::Running && end != EpisodeEnd::StepCap; }
inline bool truncated(EpisodeEnd end) { return end == EpisodeEnd::StepCap; }

}  // namespace farlab::python
