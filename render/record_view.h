#pragma once

// The lone UAV's record and a fleet's read alike here, so that a scene, a figure and a video
// frame are built by one code path for both: the lone UAV's record is a fleet of one.

#include "render/scene.h"
#include "sim/episode_record.h"
#include "sim/field.h"
#include "sim/fleet_record.h"

namespace farlab::render::record_view {

// UAV u's cell, end and battery in state k; k is a (joint) step count, u from 0.
inline int uav_count(const EpisodeRecord&) { return 1; }
inline int uav_count(const FleetRecord& r) { return r.size(); }
inline Cell cell_at(const Field&, const EpisodeRecord& r, int k, int) { return r.cells[k]; }
inline Cell cell_at(const Field& field, const FleetRecord& r, int k, int u) { return field.cell(r.states[k].uav(u).cell); }
inline EpisodeEnd end_at(const EpisodeRecord& r, int k, int) { return r.states[k].end; }
inline EpisodeEnd end_at(const FleetRecord& r, int k, int u) { return r.states[k].uav(u).end; }
inline const EpisodeState& world_at(const EpisodeRecord& r, int k) { return r.states[k]; }
inline const EpisodeState& world_at(const FleetRecord& r, int k) { return r.states[k].shared(); }
// What UAV u did in step i (from 0), if it flew then.
inline const StepResult* result_at(const EpisodeRecord& r, int i, int) { return &r.results[i]; }
inline const StepResult* result_at(const FleetRecord& r, int i, int u) {
  return r.results[i].took_step(u) ? &r.results[i].uavs[u] : nullptr;
}
inline Action action_at(const EpisodeRecord& r, int i, int) { return r.actions[i]; }
inline Action action_at(const FleetRecord& r, int i, int u) { return r.actions[i][u]; }
inline EpisodeRecord start_of(const Field& field, const EpisodeRecord&) { return replay(field, {}); }
inline FleetRecord start_of(const Field& field, const FleetRecord&) { return replay_fleet(field, {}); }

inline UavFate fate_of(EpisodeEnd end) {
  switch (end) {
    case EpisodeEnd::Landed: return UavFate::Landed;
    case EpisodeEnd::BatteryExhausted:
    case EpisodeEnd::Collision: return UavFate::Lost;
    case EpisodeEnd::Running:
    case EpisodeEnd::StepCap: break;
  }
  return UavFate::Flying;
}

inline double battery_at(const EpisodeRecord& r, int k, int) { return r.states[k].battery; }
inline double battery_at(const FleetRecord& r, int k, int u) { return r.states[k].uav(u).battery; }
inline const Metrics& metrics_at(const EpisodeRecord& r, int k) { return r.metrics_after[k]; }
inline const Metrics& metrics_at(const FleetRecord& r, int k) { return r.metrics_after[k].fleet; }

inline Scene scene_at(const Field& field, const EpisodeRecord& r, int step = -1) { return episode_scene(field, r, step); }
inline Scene scene_at(const Field& field, const FleetRecord& r, int step = -1) { return fleet_scene(field, r, step); }

}  // namespace farlab::render::record_view
