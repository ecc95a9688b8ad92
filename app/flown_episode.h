#pragma once

#include <variant>
#include <vector>

#include "planners/planner.h"
#include "sim/episode_record.h"
#include "sim/field.h"
#include "sim/fleet_record.h"
#include "sim/metrics.h"

namespace farlab::app {

// An episode the window shows: the lone UAV's record, or a fleet's (SPEC section 10) when the
// field flies more than one UAV. One value from the training session through the player, the
// Compare table and the video.
using FlownEpisode = std::variant<EpisodeRecord, FleetRecord>;

// The planner's greedy flight on its field: greedy_episode, or greedy_fleet_episode when the
// field's fleet is larger than one.
FlownEpisode greedy_flight(const Planner& planner);

// UAVs flying the episode: 1 for the lone UAV's.
int uav_count(const FlownEpisode& episode);
// (Joint) steps in the episode.
int steps_of(const FlownEpisode& episode);
// The (joint) steps whose action the planner's way-home shield chose (SPEC section 11).
const std::vector<int>& shielded_of(const FlownEpisode& episode);
// The metrics of the whole episode (a fleet's: FleetMetrics::fleet).
const Metrics& metrics_of(const FlownEpisode& episode);

}  // namespace farlab::app
