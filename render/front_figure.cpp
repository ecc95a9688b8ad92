#include "render/front_figure.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "render/portable_shapes.h"
#include "render/text.h"

namespace farlab::render {

namespace {

constexpr Rgb kFlightMark = 0x1A1A1A;

// A point's value across and up a projection; none where it has no place.
std::optional<std::pair<double, double>> place(FrontProjection projection, const ObjectiveValues& v) {
  if (projection == FrontProjection::CoverageEnergy) return std::pair{v.energy, v.coverage};
  if (!v.hr_first) return std::nullopt;
  return std::pair{*v.hr_first, v.energy};
}

// The third objective's value; none for hr_first of a flight without an HR visit.
std::optional<double> colour_value(FrontProjection projection, const ObjectiveValues& v) {
  if (projection == FrontProjection::CoverageEnergy) return v.hr_first;
  return v.coverage;
}

ChartText panel_text(FrontProjection projection) {
  if (projection == FrontProjection::CoverageEnergy)
    return {"(a) Coverage against energy", "EC (battery left)", "CR", {}};
  return {"(b) Energy against the HR rescues", "hr_first (mean HR rescue step)", "EC", {}};
}

std::string colour_label(FrontProjection projection) {
  return projection == FrontProjection::CoverageEnergy
             ? "hr_first, mean HR rescue step (dark: sooner; grey: no HR visit)"
             : "CR (dark: higher)";
}

// Every point's values, front and flights alike.
std::vector<ObjectiveValues> all_points(const FrontPoints& p) {
  std::vector<ObjectiveValues> all = p.front;
  for (const MarkedFlight& m : p.flights) all.push_back(m.point);
  return all;
}

float bar_height(const Fonts& fonts) { return std::round(2.6f * fonts.px(TextRole::Label)); }
float dot_radius(const Fonts& fonts) { return std::max(3.0f, std::round(0.32f * fonts.px(TextRole::Label))); }

FrontPanel layout_panel(FrontProjection projection, ImVec2 min, ImVec2 max, const FrontPoints& p, bool coloured,
                        const Fonts& fonts) {
  FrontPanel panel;
  panel.projection = projection;
  panel.min = min;
  panel.max = max;
  panel.coloured = coloured;
  double x_lo = std::numeric_limits<double>::infinity(), x_hi = -x_lo, y_lo = x_lo, y_hi = -x_lo, c_lo = x_lo,
         c_hi = -x_lo;
  for (const ObjectiveValues& v : all_points(p)) {
    const auto xy = place(projection, v);
    if (!xy) continue;
    x_lo = std::min(x_lo, xy->first), x_hi = std::max(x_hi, xy->first);
    y_lo = std::min(y_lo, xy->second), y_hi = std::max(y_hi, xy->second);
    if (const auto c = colour_value(projection, v)) c_lo = std::min(c_lo, *c), c_hi = std::max(c_hi, *c);
  }
  panel.coloured = coloured && c_lo <= c_hi;
  panel.colour_lo = c_lo;
  panel.colour_hi = c_hi;
  panel.area = layout_chart(min, ImVec2(max.x, max.y - (coloured ? bar_height(fonts) : 0.0f)),
                            data_range(x_lo, x_hi, 5), data_range(y_lo, y_hi, 5), panel_text(projection), fonts);
  return panel;
}

// The colour bar under a panel's plot, as wide as it, with the scale's ends.
void draw_colour_bar(ImDrawList* dl, const FrontPanel& panel, const Fonts& fonts) {
  const PlotArea& a = panel.area;
  const float top = panel.max.y - bar_height(fonts) + std::round(0.9f * fonts.px(TextRole::Label));
  const float h = std::round(0.6f * fonts.px(TextRole::Label));
  // hr_first is best low, CR best high: the bar runs from the low value to the high one.
  const bool low_best = panel.projection == FrontProjection::CoverageEnergy;
  const ImU32 left = im(low_best ? kFrontScaleBest : kFrontScaleWorst);
  const ImU32 right = im(low_best ? kFrontScaleWorst : kFrontScaleBest);
  dl->AddRectFilledMultiColor(ImVec2(a.min.x, top), ImVec2(a.max.x, top + h), left, right, right, left);
  // The scale's ends as they are, not rounded to a tick: 1/16 of the PoIs is no 0.1.
  draw_text(dl, fonts, TextRole::Tick, ImVec2(a.min.x - 4, top + 0.5f * h), im(palette::kInk),
            fmt::format("{:.4g}", panel.colour_lo), Align::End, Align::Centre);
  draw_text(dl, fonts, TextRole::Tick, ImVec2(a.max.x + 4, top + 0.5f * h), im(palette::kInk),
            fmt::format("{:.4g}", panel.colour_hi), Align::Start, Align::Centre);
  draw_text(dl, fonts, TextRole::Tick, ImVec2(0.5f * (a.min.x + a.max.x), top + h + 2), im(palette::kInk),
            colour_label(panel.projection), Align::Centre);
}

// The labels beside their marks, at the first place where one stays inside the plot and clear of
// the labels before it: beside the mark's four corners, then moved away a label's height at a time.
void draw_labels(ImDrawList* dl, const FrontPanel& panel, const FrontPoints& p, const Fonts& fonts) {
  const PlotArea& a = panel.area;
  std::vector<std::pair<ImVec2, ImVec2>> placed;
  for (const MarkedFlight& m : p.flights) {
    const auto c = front_pixel(panel, m.point);
    if (!c) continue;
    const ImVec2 size = text_size(fonts, TextRole::Tick, m.label);
    const float d = 1.8f * dot_radius(fonts) + 3;
    std::vector<ImVec2> corners;
    for (int k = 0; k < 4; ++k)
      for (const auto& [right, below] : {std::pair{true, false}, {false, false}, {true, true}, {false, true}})
        corners.emplace_back(right ? c->x + d : c->x - d - size.x,
                             below ? c->y + d + k * size.y : c->y - d - (k + 1) * size.y);
    const auto clear = [&](ImVec2 at) {
      if (at.x < a.min.x || at.y < a.min.y || at.x + size.x > a.max.x || at.y + size.y > a.max.y) return false;
      return std::none_of(placed.begin(), placed.end(), [&](const auto& box) {
        return at.x < box.second.x && box.first.x < at.x + size.x && at.y < box.second.y && box.first.y < at.y + size.y;
      });
    };
    const auto at = std::find_if(corners.begin(), corners.end(), clear);
    const ImVec2 where = at == corners.end() ? corners.front() : *at;
    placed.emplace_back(where, ImVec2(where.x + size.x, where.y + size.y));
    draw_text(dl, fonts, TextRole::Tick, where, im(palette::kInk), m.label);
  }
}

void draw_panel(ImDrawList* dl, const FrontPanel& panel, const FrontPoints& p, const Fonts& fonts) {
  const PlotArea& a = panel.area;
  draw_chart_axes(dl, a, panel.min, panel_text(panel.projection), fonts);
  const float r = dot_radius(fonts);
  dl->PushClipRect(ImVec2(a.min.x - 2 * r, a.min.y - 2 * r), ImVec2(a.max.x + 2 * r, a.max.y + 2 * r), true);
  for (const ObjectiveValues& v : p.front)
    if (const auto c = front_pixel(panel, v)) {
      add_circle_filled(dl, *c, r, im(front_colour(panel, v)), 16);
      add_circle(dl, *c, r, im(palette::kFrame), 16, 1.0f);
    }
  const float line = std::max(1.5f, std::round(0.12f * fonts.px(TextRole::Label)));
  const float s = 1.8f * r;
  for (const MarkedFlight& m : p.flights) {
    const auto c = front_pixel(panel, m.point);
    if (!c) continue;
    if (m.on_front) {
      add_circle(dl, *c, s, im(kFlightMark), 24, line);
    } else {
      add_line(dl, ImVec2(c->x - s, c->y - s), ImVec2(c->x + s, c->y + s), im(kFlightMark), line);
      add_line(dl, ImVec2(c->x - s, c->y + s), ImVec2(c->x + s, c->y - s), im(kFlightMark), line);
    }
  }
  dl->PopClipRect();
  draw_labels(dl, panel, p, fonts);
  if (panel.coloured) draw_colour_bar(dl, panel, fonts);
}

}  // namespace

FrontLayout layout_front_figure(ImVec2 min, ImVec2 max, const FrontPoints& p, const Fonts& fonts) {
  FrontLayout l;
  const float margin = std::round(0.025f * std::min(max.x - min.x, max.y - min.y));
  float y = min.y + margin;
  l.title_y = y;
  if (!p.title.empty()) y += std::round(1.4f * fonts.px(TextRole::Title));
  l.key_y = y;
  y += std::round(1.6f * fonts.px(TextRole::Tick));
  if (!p.hr_objective) {
    l.panels.push_back(layout_panel(FrontProjection::CoverageEnergy, ImVec2(min.x + margin, y),
                                    ImVec2(max.x - margin, max.y - margin), p, false, fonts));
    return l;
  }
  const float gap = std::round(1.5f * fonts.px(TextRole::Label));
  const float half = 0.5f * (max.x - min.x - 2 * margin - gap);
  l.panels.push_back(layout_panel(FrontProjection::CoverageEnergy, ImVec2(min.x + margin, y),
                                  ImVec2(min.x + margin + half, max.y - margin), p, true, fonts));
  l.panels.push_back(layout_panel(FrontProjection::EnergyHrFirst, ImVec2(min.x + margin + half + gap, y),
                                  ImVec2(max.x - margin, max.y - margin), p, true, fonts));
  return l;
}

std::optional<ImVec2> front_pixel(const FrontPanel& panel, const ObjectiveValues& point) {
  const auto xy = place(panel.projection, point);
  if (!xy) return std::nullopt;
  return panel.area.map(xy->first, xy->second);
}

Rgb front_colour(const FrontPanel& panel, const ObjectiveValues& point) {
  if (!panel.coloured) return kFrontScaleBest;
  const std::optional<double> value = colour_value(panel.projection, point);
  if (!value) return kFrontNoValue;
  const double span = panel.colour_hi - panel.colour_lo;
  float t = span > 0 ? static_cast<float>((*value - panel.colour_lo) / span) : 0.0f;
  // hr_first is best low, CR best high.
  if (panel.projection == FrontProjection::EnergyHrFirst) t = 1 - t;
  return mix(kFrontScaleBest, kFrontScaleWorst, t);
}

int front_point_at(const FrontLayout& layout, const FrontPoints& points, ImVec2 at, float radius) {
  int best = -1;
  float best_d2 = radius * radius;
  for (const FrontPanel& panel : layout.panels)
    for (std::size_t i = 0; i < points.front.size(); ++i)
      if (const auto c = front_pixel(panel, points.front[i])) {
        const float dx = c->x - at.x, dy = c->y - at.y, d2 = dx * dx + dy * dy;
        if (d2 <= best_d2) best_d2 = d2, best = static_cast<int>(i);
      }
  return best;
}

void draw_front_figure(ImDrawList* dl, ImVec2 min, ImVec2 max, const FrontPoints& p, const Fonts& fonts,
                       bool background) {
  const FrontLayout l = layout_front_figure(min, max, p, fonts);
  if (background) dl->AddRectFilled(min, max, im(palette::kPaper));
  if (!p.title.empty())
    draw_text(dl, fonts, TextRole::Title, ImVec2(0.5f * (min.x + max.x), l.title_y), im(palette::kInk), p.title,
              Align::Centre);
  const std::string key = p.flights.empty()
                              ? "dots: the front"
                              : "dots: the front \u00b7 ring: a flight on it \u00b7 cross: a flight it dominates";
  draw_text(dl, fonts, TextRole::Tick, ImVec2(0.5f * (min.x + max.x), l.key_y), im(palette::kMutedInk), key,
            Align::Centre);
  for (const FrontPanel& panel : l.panels) draw_panel(dl, panel, p, fonts);
}

}  // namespace farlab::render
