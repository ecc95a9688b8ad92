#include "render/front_figure.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <vector>

#include "render/chart_axes.h"
#include "render/palette.h"
#include "render/portable_shapes.h"
#include "render/text.h"

namespace farlab::render {

namespace {

// The colour scale of the third objective: deep violet for its best end, amber for its worst,
// hues the risk classes of the field do not use.
constexpr Rgb kScaleBest = 0x3B0F70;
constexpr Rgb kScaleWorst = 0xF2B134;
constexpr Rgb kFlightMark = 0x1A1A1A;
constexpr Rgb kNoColour = 0xB4B4B4;  // a point without the colour's objective

// One projection: which value goes across, which up, which is the colour, and whether a point
// has a place on it.
struct Projection {
  ChartText text;
  std::function<double(const ObjectiveValues&)> x, y;
  std::function<std::optional<double>(const ObjectiveValues&)> colour;  // none: grey
  std::function<bool(const ObjectiveValues&)> shown;
  std::string colour_label;
  bool colour_lower_better = false;
  bool coloured = true;
};

template <class Value>
std::pair<double, double> span_of(const FrontPoints& p, const Value& f,
                                  const std::function<bool(const ObjectiveValues&)>& shown) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  const auto take = [&](const ObjectiveValues& v) {
    const std::optional<double> value = f(v);
    if (!shown(v) || !value) return;
    lo = std::min(lo, *value);
    hi = std::max(hi, *value);
  };
  for (const ObjectiveValues& v : p.front) take(v);
  for (const MarkedFlight& m : p.flights) take(m.point);
  return {lo, hi};
}

void draw_projection(ImDrawList* dl, ImVec2 min, ImVec2 max, const FrontPoints& p, const Projection& pr,
                     const Fonts& fonts) {
  const float bar_h = pr.coloured ? std::round(2.6f * fonts.px(TextRole::Label)) : 0.0f;
  const auto some = [](const std::function<double(const ObjectiveValues&)>& f) {
    return [&f](const ObjectiveValues& v) { return std::optional<double>(f(v)); };
  };
  const auto [x_lo, x_hi] = span_of(p, some(pr.x), pr.shown);
  const auto [y_lo, y_hi] = span_of(p, some(pr.y), pr.shown);
  // Plain names, not a structured binding: clang 14 refuses to capture those in a lambda.
  const std::pair<double, double> colour_span = span_of(p, pr.colour, pr.shown);
  const double c_lo = colour_span.first, c_hi = colour_span.second;
  const PlotArea a = layout_chart(min, ImVec2(max.x, max.y - bar_h), data_range(x_lo, x_hi, 5),
                                  data_range(y_lo, y_hi, 5), pr.text, fonts);
  draw_chart_axes(dl, a, min, pr.text, fonts);
  const auto colour_of = [&](const ObjectiveValues& v) {
    if (!pr.coloured) return kScaleBest;
    const std::optional<double> value = pr.colour(v);
    if (!value) return kNoColour;
    float t = c_hi > c_lo ? static_cast<float>((*value - c_lo) / (c_hi - c_lo)) : 0.0f;
    if (!pr.colour_lower_better) t = 1 - t;
    return mix(kScaleBest, kScaleWorst, t);
  };
  const float r = std::max(3.0f, std::round(0.32f * fonts.px(TextRole::Label)));
  dl->PushClipRect(ImVec2(a.min.x - 2 * r, a.min.y - 2 * r), ImVec2(a.max.x + 2 * r, a.max.y + 2 * r), true);
  for (const ObjectiveValues& v : p.front) {
    if (!pr.shown(v)) continue;
    const ImVec2 c = a.map(pr.x(v), pr.y(v));
    add_circle_filled(dl, c, r, im(colour_of(v)), 16);
    add_circle(dl, c, r, im(palette::kFrame), 16, 1.0f);
  }
  const float line = std::max(1.5f, std::round(0.12f * fonts.px(TextRole::Label)));
  for (const MarkedFlight& m : p.flights) {
    if (!pr.shown(m.point)) continue;
    const ImVec2 c = a.map(pr.x(m.point), pr.y(m.point));
    const float s = 1.8f * r;
    if (m.on_front) {
      add_circle(dl, c, s, im(kFlightMark), 24, line);
    } else {
      add_line(dl, ImVec2(c.x - s, c.y - s), ImVec2(c.x + s, c.y + s), im(kFlightMark), line);
      add_line(dl, ImVec2(c.x - s, c.y + s), ImVec2(c.x + s, c.y - s), im(kFlightMark), line);
    }
  }
  dl->PopClipRect();
  // The labels beside their marks, at the first corner where one stays inside the plot and clear
  // of the labels before it.
  std::vector<std::pair<ImVec2, ImVec2>> placed;
  for (const MarkedFlight& m : p.flights) {
    if (!pr.shown(m.point)) continue;
    const ImVec2 c = a.map(pr.x(m.point), pr.y(m.point));
    const ImVec2 size = text_size(fonts, TextRole::Tick, m.label);
    const float d = 1.8f * r + 3;
    // Beside the mark's four corners, then moved away from it a label's height at a time.
    std::vector<ImVec2> corners;
    for (int k = 0; k < 4; ++k)
      for (const auto& [right, below] : {std::pair{true, false}, {false, false}, {true, true}, {false, true}})
        corners.emplace_back(right ? c.x + d : c.x - d - size.x,
                             below ? c.y + d + k * size.y : c.y - d - (k + 1) * size.y);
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
  if (!pr.coloured || c_lo > c_hi) return;
  // The colour bar under the plot, as wide as it, best end first.
  const float top = max.y - bar_h + std::round(0.9f * fonts.px(TextRole::Label));
  const float h = std::round(0.6f * fonts.px(TextRole::Label));
  const float w = a.max.x - a.min.x;
  const ImU32 left = im(mix(kScaleBest, kScaleWorst, pr.colour_lower_better ? 0.0f : 1.0f));
  const ImU32 right = im(mix(kScaleBest, kScaleWorst, pr.colour_lower_better ? 1.0f : 0.0f));
  dl->AddRectFilledMultiColor(ImVec2(a.min.x, top), ImVec2(a.min.x + w, top + h), left, right, right, left);
  // The scale's ends as they are, not rounded to a tick: 1/16 of the PoIs is no 0.1.
  const std::string lo_text = fmt::format("{:.4g}", c_lo), hi_text = fmt::format("{:.4g}", c_hi);
  draw_text(dl, fonts, TextRole::Tick, ImVec2(a.min.x - 4, top + 0.5f * h), im(palette::kInk), lo_text, Align::End,
            Align::Centre);
  draw_text(dl, fonts, TextRole::Tick, ImVec2(a.max.x + 4, top + 0.5f * h), im(palette::kInk), hi_text, Align::Start,
            Align::Centre);
  draw_text(dl, fonts, TextRole::Tick, ImVec2(0.5f * (a.min.x + a.max.x), top + h + 2), im(palette::kInk),
            pr.colour_label, Align::Centre);
}

}  // namespace

void draw_front_figure(ImDrawList* dl, ImVec2 min, ImVec2 max, const FrontPoints& p, const Fonts& fonts,
                       bool background) {
  if (background) dl->AddRectFilled(min, max, im(palette::kPaper));
  const float margin = std::round(0.025f * std::min(max.x - min.x, max.y - min.y));
  float y = min.y + margin;
  if (!p.title.empty()) {
    draw_text(dl, fonts, TextRole::Title, ImVec2(0.5f * (min.x + max.x), y), im(palette::kInk), p.title, Align::Centre);
    y += std::round(1.4f * fonts.px(TextRole::Title));
  }
  const std::string key = p.flights.empty()
                              ? "dots: the front"
                              : "dots: the front \u00b7 ring: a flight on it \u00b7 cross: a flight it dominates";
  draw_text(dl, fonts, TextRole::Tick, ImVec2(0.5f * (min.x + max.x), y), im(palette::kMutedInk), key, Align::Centre);
  y += std::round(1.6f * fonts.px(TextRole::Tick));

  const auto always = [](const ObjectiveValues&) { return true; };
  const auto has_hr = [](const ObjectiveValues& v) { return v.hr_first.has_value(); };
  const auto coverage = [](const ObjectiveValues& v) { return v.coverage; };
  const auto energy = [](const ObjectiveValues& v) { return v.energy; };
  const auto hr_first = [](const ObjectiveValues& v) { return v.hr_first.value_or(0.0); };
  const auto hr_colour = [](const ObjectiveValues& v) { return v.hr_first; };
  const auto cr_colour = [](const ObjectiveValues& v) { return std::optional<double>(v.coverage); };

  const Projection cr_ec{
      {"(a) Coverage against energy", "EC (battery left)", "CR", {}},    energy, coverage,      hr_colour, always,
      "hr_first, mean HR rescue step (dark: sooner; grey: no HR visit)", true,   p.hr_objective};
  const float gap = std::round(1.5f * fonts.px(TextRole::Label));
  if (!p.hr_objective) {
    draw_projection(dl, ImVec2(min.x + margin, y), ImVec2(max.x - margin, max.y - margin), p, cr_ec, fonts);
    return;
  }
  const float half = 0.5f * (max.x - min.x - 2 * margin - gap);
  const Projection ec_hr{{"(b) Energy against the HR rescues", "hr_first (mean HR rescue step)", "EC", {}},
                         hr_first,
                         energy,
                         cr_colour,
                         has_hr,
                         "CR (dark: higher)",
                         false,
                         true};
  draw_projection(dl, ImVec2(min.x + margin, y), ImVec2(min.x + margin + half, max.y - margin), p, cr_ec, fonts);
  draw_projection(dl, ImVec2(min.x + margin + half + gap, y), ImVec2(max.x - margin, max.y - margin), p, ec_hr, fonts);
}

}  // namespace farlab::render
