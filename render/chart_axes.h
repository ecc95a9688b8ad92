#pragma once

#include <imgui.h>

#include <string>
#include <vector>

#include "render/fonts.h"

namespace farlab::render {

// An axis' range and its tick values: round numbers, 1, 2 or 5 times a power of ten apart.
struct AxisRange {
  double lo = 0;
  double hi = 1;
  double step = 0.2;
  std::vector<double> ticks;
};

// The range [lo, hi] widened out to whole tick steps, with about `count` ticks: follows the
// data. `from_zero` also takes in 0 (bars start at zero). Degenerate or non-finite input
// gives a unit range.
AxisRange data_range(double lo, double hi, int count, bool from_zero = false);
// Exactly [lo, hi], with the round ticks that fall inside (episode axes).
AxisRange exact_range(double lo, double hi, int count);
// A tick value as text, with as many decimals as the step needs ("0.25", "1500", "1.5e+06").
std::string tick_label(double value, double step);
// The largest power of ten at most x (1 unless 1e-300 <= x < inf), by comparisons alone: glibc's
// log10 and pow go through a logarithm whose last bit differs between FMA and SSE2 processors,
// which at a power of ten's edge picks the decade below on one machine and not on another.
double decade(double x);

// The text around a chart.
struct ChartText {
  std::string title;
  std::string x_label;
  std::string y_label;
  std::vector<std::string> categories;  // a categorical x axis: one label per slot, lines split by '\n'
};

// Where a chart plots: the pixel rectangle and the data ranges it shows.
struct PlotArea {
  ImVec2 min, max;
  AxisRange x, y;
  ImVec2 map(double x_value, double y_value) const;
  float x_pixel(double x_value) const;
  float y_pixel(double y_value) const;
};

// The plot rectangle left inside [min, max] once the title, tick labels and axis labels have
// their room. With categories the x range is [0, categories] and each slot is one unit wide.
PlotArea layout_chart(ImVec2 min, ImVec2 max, const AxisRange& x, const AxisRange& y, const ChartText& text,
                      const Fonts& fonts);
// Draws the title, grid lines, ticks, tick labels, axis labels and the frame of a chart.
void draw_chart_axes(ImDrawList* dl, const PlotArea& area, ImVec2 min, const ChartText& text, const Fonts& fonts);

}  // namespace farlab::render
