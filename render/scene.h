#pragma once

#include <imgui.h>

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "render/field_view.h"
#include "render/fonts.h"
#include "sim/cell_overlay.h"
#include "sim/episode_record.h"
#include "sim/fleet_record.h"
#include "sim/field.h"
#include "sim/fire_chances.h"

namespace farlab::render {

// A UAV, on `from`, tried to fly into the fire or obstacle cell `into` (or another UAV's) at `step`.
struct CollisionMark {
  Cell from;
  Cell into;
  int step = 0;
};

// How a UAV stands at the step a scene shows (SPEC section 10).
enum class UavFate : std::uint8_t { Flying, Landed, Lost };

// One UAV's part of a scene: its path so far and its marker.
struct Flight {
  std::vector<Cell> path;   // cells flown in step order, the start first; fewer than two: no path drawn
  std::optional<Cell> uav;  // where its marker is drawn; none: not drawn
  UavFate fate = UavFate::Flying;  // a lost UAV's marker is struck through
};

// Everything a scene picture shows, as plain data: the window and the headless renderer
// both build one from their state and draw it with draw_scene.
struct Scene {
  const Field* field = nullptr;
  // One per UAV in UAV order (0..K-1), each path and marker in its colours (palette::kUavColors):
  // the lone UAV is a fleet of one. None: no path and no UAV drawn.
  std::vector<Flight> flights;
  int path_steps = 0;  // steps the colour ramps span: the whole episode, so a partial path keeps its colours
  std::vector<CollisionMark> collisions;
  std::vector<int> rescue_step;  // per PoI: the step it was visited at, or -1; empty: none visited
  std::optional<CellOverlay> overlay;
  // On a dynamic field (SPEC section 7), the state whose fire and PoIs are drawn: the fire of
  // its tick, each PoI where it stands with its class then, lost PoIs burnt. None: as defined.
  std::optional<EpisodeState> state;
  // The arrival-time overlay of a dynamic field: each cell the fire reaches later, tinted by
  // when and labelled with the step after which it ignites.
  bool arrival = false;
  // A forecast from the state shown (SPEC section 11): each cell tinted by its chance to be
  // burning some ticks ahead, clear at 0 to deep red at 1, and round each waiting PoI its
  // chance to be lost by then.
  std::optional<FireChances> forecast;
  bool number_rescues = true;  // the step inside each visited PoI; false: a check mark
};

// The scene of a recorded episode after `step` steps (all of them for step < 0), with the UAV
// where it is then. An empty record ({}): the field alone, the UAV on the base.
Scene episode_scene(const Field& field, const EpisodeRecord& episode, int step = -1);
// The same of a fleet's episode after `step` joint steps: every UAV's path and where each is
// then, a landed one on the base, a lost one struck through where it was lost. A fleet of one
// gives the scene of the lone UAV's record of the same flight.
Scene fleet_scene(const Field& field, const FleetRecord& episode, int step = -1);

// Draws the scene's field into `view`: free cells paper white (unless `background` is false:
// drawn on paper already), the other cells, value heat, grid, greedy arrows, path and
// collisions, PoIs, UAV, in that order.
void draw_scene(ImDrawList* dl, const FieldView& view, const Scene& scene, const Fonts& fonts, bool background = true);

// The steps after which the cells of a dynamic field ignite: fire sources 0, kNeverBurns for
// cells the fire never reaches (SPEC section 7: tick k follows step k * every).
std::vector<int> arrival_steps(const Field& field);
// The first and last of those steps after the start, if the fire spreads at all.
std::optional<std::pair<int, int>> arrival_range(std::span<const int> steps);

// The lowest and highest finite value of an overlay, if it has any.
std::optional<std::pair<double, double>> value_range(const CellOverlay& overlay);

}  // namespace farlab::render
