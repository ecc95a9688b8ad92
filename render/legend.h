#pragma once

#include <imgui.h>

#include <span>
#include <string>
#include <vector>

#include "render/fonts.h"
#include "render/palette.h"
#include "render/scene.h"

namespace farlab::render {

// The symbol a legend entry shows: a scene mark, or a chart's line or bar colour.
enum class LegendSymbol {
  Fire,
  Obstacle,
  Base,
  NoFly,
  HighRiskPoi,
  ModerateRiskPoi,
  LowRiskPoi,
  Rescued,
  Path,
  Collision,
  Uav,
  GreedyArrow,
  ValueHeat,
  LostPoi,
  ArrivalHeat,
  Bar,        // a filled block of `color`
  Line,       // a bold line of `color`
  FaintLine,  // a thin, pale line of `color`
  // After the chart's symbols, so that the pinned picture of every symbol up to FaintLine
  // (tests/render/golden_pixels_test.cpp) keeps its pixels.
  ForecastHeat,
  LostChance,
  LostUav,
};

struct LegendItem {
  LegendSymbol symbol;
  std::string label;
  Rgb color = 0;
  int uav = 0;  // whose colours a Path or Uav symbol shows (palette::kUavColors)
};

// The entries for what a scene shows: each kind of cell and PoI present, rescues, the path
// and collisions if there are any, the UAV, the overlay. A fleet's UAVs get an entry each, its
// path's colours, its marker and "UAV u" (numbered from 0, as the trajectory files order them).
std::vector<LegendItem> scene_legend(const Scene& scene);

// The size of the boxed legend, its entries flowing into rows no wider than `max_width`.
ImVec2 legend_size(std::span<const LegendItem> items, float max_width, const Fonts& fonts);
// Draws the boxed legend with its top-left corner at `min`, on the figure's paper (the box is
// not filled).
void draw_legend(ImDrawList* dl, ImVec2 min, float max_width, std::span<const LegendItem> items, const Fonts& fonts);

}  // namespace farlab::render
