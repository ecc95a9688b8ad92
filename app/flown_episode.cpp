#include "app/flown_episode.h"

namespace farlab::app {

FlownEpisode greedy_flight(const Planner& planner) {
  if (planner.field().fleet_size() > 1) return greedy_fleet_episode(planner);
  return greedy_episode(planner);
}

int uav_count(const FlownEpisode& episode) {
  const auto* fleet = std::get_if<FleetRecord>(&episode);
  return fleet && !fleet->states.empty() ? fleet->size() : 1;
}

int steps_of(const FlownEpisode& episode) {
  return std::visit([](const auto& r) { return r.steps(); }, episode);
}

const std::vector<int>& shielded_of(const FlownEpisode& episode) {
  return std::visit([](const auto& r) -> const std::vector<int>& { return r.shielded; }, episode);
}

const Metrics& metrics_of(const FlownEpisode& episode) {
  if (const auto* fleet = std::get_if<FleetRecord>(&episode)) return fleet->metrics.fleet;
  return std::get<EpisodeRecord>(episode).metrics;
}

}  // namespace farlab::app
