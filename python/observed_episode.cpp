#include "python/observed_episode.h"

#include <algorithm>
#include <bit>
#include <cstdint>

#include "sim/world.h"

namespace farlab::python {

namespace {

float& at(std::span<float> obs, const Field& field, int plane, int cell) {
  return obs[static_cast<std::size_t>(plane) * field.cell_count() + cell];
}

void write_battery_plane(const Field& field, const EpisodeState& state, std::span<float> obs) {
  const float battery = static_cast<float>(std::clamp(state.battery / field.params().CE, 0.0, 1.0));
  const std::span<float> plane = obs.subspan(static_cast<std::size_t>(kBatteryPlane) * field.cell_count(),
                                             static_cast<std::size_t>(field.cell_count()));
  std::fill(plane.begin(), plane.end(), battery);
}

// A PoI's cell in the unvisited planes, after its visit.
void clear_poi(const Field& field, int cell, std::span<float> obs) {
  for (ObservationPlane p :
       {ObservationPlane::UnvisitedHigh, ObservationPlane::UnvisitedModerate, ObservationPlane::UnvisitedLow})
    at(obs, field, static_cast<int>(p), cell) = 0;
}

}  // namespace

void write_planes(const Field& field, const EpisodeState& state, std::span<float> obs) {
  // sim's layout ends in one battery float where our battery plane starts: the plane overwrites it.
  write_observation(Present(field, state), obs);
  write_battery_plane(field, state, obs);
}

void observe(const Field& field, const EpisodeState& state, std::span<const float> start, std::span<float> obs) {
  if (state.tick > 0) {  // the fire, the PoIs lost, their classes and cells are no longer the start's
    write_planes(field, state, obs);
    return;
  }
  std::copy(start.begin(), start.end(), obs.begin());
  at(obs, field, static_cast<int>(ObservationPlane::Uav), field.base_index()) = 0;
  at(obs, field, static_cast<int>(ObservationPlane::Uav), state.cell) = 1;
  const auto& words = state.visited.words();
  for (std::size_t w = 0; w < words.size(); ++w)
    for (std::uint64_t bits = words[w]; bits; bits &= bits - 1)
      clear_poi(field, poi_cell(field, state, static_cast<int>(64 * w) + std::countr_zero(bits)), obs);
  write_battery_plane(field, state, obs);
}

void update_planes(const Field& field, int from, int tick, const EpisodeState& after, const StepResult& result,
                   std::span<float> obs) {
  if (after.tick != tick) {  // the fire spread: fire, PoIs lost, their classes and cells all change
    write_planes(field, after, obs);
    return;
  }
  if (after.cell != from) {
    at(obs, field, static_cast<int>(ObservationPlane::Uav), from) = 0;
    at(obs, field, static_cast<int>(ObservationPlane::Uav), after.cell) = 1;
  }
  if (result.event == StepEvent::Visit) clear_poi(field, poi_cell(field, after, result.poi), obs);
  write_battery_plane(field, after, obs);
}

void ObservedEpisode::reset(const Field& field, std::span<float> obs) {
  state_ = start_episode(field);
  log_.restart(field);
  write_planes(field, state_, obs);
}

StepResult ObservedEpisode::step(const Field& field, Action action, std::span<float> obs) {
  const int from = state_.cell;
  const int tick = state_.tick;
  const StepResult r = farlab::step(field, state_, action);
  log_.record(action, state_, r);
  update_planes(field, from, tick, state_, r, obs);
  return r;
}

}  // namespace farlab::python
