#include "render/results_figure.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "render/legend.h"
#include "render/palette.h"
#include "render/text.h"

namespace farlab::render {

namespace {

template <typename T>
std::vector<T> unique_in_order(std::span<const ResultRow> rows, T ResultRow::*field) {
  std::vector<T> out;
  for (const ResultRow& r : rows)
    if (std::find(out.begin(), out.end(), r.*field) == out.end()) out.push_back(r.*field);
  return out;
}

std::vector<LegendItem> planner_legend(const ResultsLayout& l) {
  std::vector<LegendItem> items;
  for (std::size_t i = 0; i < l.planners.size(); ++i) items.push_back({LegendSymbol::Bar, l.planners[i], l.colors[i]});
  return items;
}

std::string base_name(const std::string& planner) { return planner.substr(0, planner.find(' ')); }

// A planner's colour; its second and further presets ("qlearning (paper)") in lighter shades.
std::vector<std::uint32_t> colors_of(const std::vector<std::string>& planners) {
  std::vector<std::uint32_t> colors;
  for (std::size_t i = 0; i < planners.size(); ++i) {
    int earlier = 0;
    for (std::size_t j = 0; j < i; ++j) earlier += base_name(planners[j]) == base_name(planners[i]);
    colors.push_back(mix(planner_color(planners[i], i), 0xFFFFFF, std::min(0.7f, 0.35f * earlier)));
  }
  return colors;
}

}  // namespace

std::string display_group(const std::string& group) {
  std::string s = group;
  if (!s.empty() && s[0] >= 'a' && s[0] <= 'z') s[0] = static_cast<char>(s[0] - 'a' + 'A');
  return s;
}

ResultsCharts paper_charts(std::span<const ResultRow> rows) {
  ResultsCharts out;
  const std::array<std::pair<const char*, MeanStd ResultRow::*>, 3> metrics = {
      {{"Coverage ratio (CR)", &ResultRow::coverage},
       {"Safety ratio (SR)", &ResultRow::safety},
       {"Energy conservation (EC)", &ResultRow::energy}}};
  for (const auto& [title, field] : metrics) {
    ResultsChart& c = out.charts.emplace_back();
    c.title = title;
    for (const ResultRow& r : rows) c.values.push_back(r.*field);
  }
  return out;
}

std::uint32_t planner_color(const std::string& planner, std::size_t index) {
  // Colour-blind-safe hues (Okabe and Ito), fixed per planner so figures can be compared.
  const std::string base = base_name(planner);
  if (base == "qlearning") return 0x0072B2;
  if (base == "ddqn") return 0xE69F00;
  if (base == "a2c") return 0x009E73;
  if (base == "ga") return 0xCC79A7;
  if (base == "oracle") return 0x7F7F7F;
  constexpr std::array<std::uint32_t, 4> others = {0xD55E00, 0x56B4E9, 0xF0E442, 0x000000};
  return others[index % others.size()];
}

ResultsLayout layout_results_figure(ImVec2 min, ImVec2 max, std::span<const ResultRow> rows,
                                    const ResultsCharts& charts, const Fonts& fonts) {
  ResultsLayout l;
  const auto groups = unique_in_order(rows, &ResultRow::group);
  l.planners = unique_in_order(rows, &ResultRow::planner);
  l.colors = colors_of(l.planners);
  l.title = !charts.title.empty() ? charts.title
            : groups.size() == 1  ? "Results of " + display_group(groups[0])
                                  : "Results";
  const float margin = std::round(0.02f * std::min(max.x - min.x, max.y - min.y) + 0.5f * fonts.px(TextRole::Label));
  const float gap = std::round(1.2f * fonts.px(TextRole::Label));
  float y = min.y + margin;
  l.title_y = y;
  y += std::round(1.3f * fonts.px(TextRole::Title));
  if (groups.empty()) return l;
  const auto legend = planner_legend(l);
  l.legend_size = legend_size(legend, max.x - min.x - 2 * margin, fonts);
  l.legend_min = ImVec2(std::round(0.5f * (min.x + max.x - l.legend_size.x)), y);
  y += l.legend_size.y + gap;

  // With several groups each row of panels gets a heading naming its preset.
  const float heading = groups.size() > 1 ? std::round(1.4f * fonts.px(TextRole::Title)) : 0;
  const float row_h = (max.y - margin - y - gap * (groups.size() - 1)) / static_cast<float>(groups.size()) - heading;
  const int columns = std::max(1, std::min(charts.columns, static_cast<int>(charts.charts.size())));
  const int lines = (static_cast<int>(charts.charts.size()) + columns - 1) / columns;
  const float panel_w = (max.x - min.x - 2 * margin - (columns - 1) * gap) / columns;
  const float panel_h = (row_h - (lines - 1) * gap) / lines;
  for (std::size_t g = 0; g < groups.size(); ++g) {
    std::vector<std::size_t> members;
    for (std::size_t i = 0; i < rows.size(); ++i)
      if (rows[i].group == groups[g]) members.push_back(i);
    std::vector<std::string> configurations;
    for (std::size_t i : members)
      if (std::find(configurations.begin(), configurations.end(), rows[i].configuration) == configurations.end())
        configurations.push_back(rows[i].configuration);
    for (std::size_t chart = 0; chart < charts.charts.size(); ++chart) {
      const ResultsChart& spec = charts.charts[chart];
      // Up to the highest error bar, but a ratio has no axis beyond 1 for a standard deviation
      // that would carry past it; below 0 only for a count with a bar there (a PoI count is never
      // negative, whatever its standard deviation says).
      double top = 0, highest_mean = 0, bottom = 0;
      for (std::size_t i : members) {
        if (!spec.values[i]) continue;
        top = std::max(top, spec.values[i]->mean + spec.values[i]->std);
        highest_mean = std::max(highest_mean, spec.values[i]->mean);
        bottom = std::min(bottom, spec.values[i]->mean);
      }
      if (spec.scale == ChartScale::Ratio) {
        top = std::max(highest_mean, std::min(top, 1.0));
        bottom = 0;
      }
      ResultsPanel p;
      p.group = groups[g];
      p.chart = chart;
      const float row_top = std::round(y + g * (row_h + heading + gap));
      if (chart == 0 && heading > 0) l.headings.push_back({display_group(groups[g]), ImVec2(min.x + margin, row_top)});
      const auto column = static_cast<int>(chart) % columns, line = static_cast<int>(chart) / columns;
      p.min = ImVec2(std::round(min.x + margin + column * (panel_w + gap)), row_top + heading + line * (panel_h + gap));
      p.text.title = spec.title;
      p.text.y_label = spec.y_label;
      p.text.categories = configurations;
      p.area = layout_chart(p.min, ImVec2(p.min.x + panel_w, p.min.y + panel_h), AxisRange{},
                            data_range(bottom, top, 5, true), p.text, fonts);
      // Bars: each configuration's slot holds the planners side by side in 80% of its width.
      const float slot = (p.area.max.x - p.area.min.x) / static_cast<float>(configurations.size());
      const float bar = 0.8f * slot / static_cast<float>(l.planners.size());
      for (std::size_t i : members) {
        if (!spec.values[i]) continue;
        const double mean = spec.values[i]->mean;
        const auto c =
            std::find(configurations.begin(), configurations.end(), rows[i].configuration) - configurations.begin();
        const auto k = std::find(l.planners.begin(), l.planners.end(), rows[i].planner) - l.planners.begin();
        const float x0 = std::round(p.area.min.x + c * slot + 0.1f * slot + k * bar);
        const float x1 =
            std::round(p.area.min.x + c * slot + 0.1f * slot + (k + 1) * bar) - std::max(1.0f, std::round(0.12f * bar));
        const float y0 = std::round(p.area.y_pixel(std::max(0.0, mean)));
        const float y1 = std::round(p.area.y_pixel(std::min(0.0, std::max(p.area.y.lo, mean))));
        l.bars.push_back({ImVec2(x0, y0), ImVec2(x1, y1), i, chart, l.panels.size()});
      }
      l.panels.push_back(std::move(p));
    }
  }
  return l;
}

void draw_results_figure(ImDrawList* dl, ImVec2 min, ImVec2 max, std::span<const ResultRow> rows,
                         const ResultsCharts& charts, const Fonts& fonts, bool background) {
  const ResultsLayout l = layout_results_figure(min, max, rows, charts, fonts);
  if (background) dl->AddRectFilled(min, max, im(palette::kPaper));
  draw_text(dl, fonts, TextRole::Title, ImVec2(0.5f * (min.x + max.x), l.title_y), im(palette::kInk), l.title,
            Align::Centre);
  draw_legend(dl, l.legend_min, l.legend_size.x + 1, planner_legend(l), fonts);
  for (const auto& [text, at] : l.headings)
    draw_text(dl, fonts, TextRole::Title, at, im(palette::kInk), text, Align::Start, Align::Start);
  for (const ResultsPanel& p : l.panels) draw_chart_axes(dl, p.area, p.min, p.text, fonts);
  const float line = std::max(1.0f, std::round(fonts.px(TextRole::Tick) / 14));
  for (const BarPlacement& b : l.bars) {
    const auto k = std::find(l.planners.begin(), l.planners.end(), rows[b.row].planner) - l.planners.begin();
    dl->AddRectFilled(b.min, b.max, im(l.colors[k]));
  }
  // The standard deviation over seeds as error bars with caps, over all the bars.
  const ImU32 ink = im(palette::kInk);
  for (const BarPlacement& b : l.bars) {
    const MeanStd& m = *charts.charts[b.chart].values[b.row];
    if (!(m.std > 0)) continue;
    const PlotArea& area = l.panels[b.panel].area;
    const float cx = std::round(0.5f * (b.min.x + b.max.x));
    const float cap = std::max(2.0f, std::round(0.22f * (b.max.x - b.min.x)));
    const float top = std::round(area.y_pixel(std::min(area.y.hi, m.mean + m.std)));
    const float bottom = std::round(area.y_pixel(std::max(area.y.lo, m.mean - m.std)));
    // Whole pixels, the stem centred on the bar's middle column.
    const float left = cx - std::floor(0.5f * line);
    dl->AddRectFilled(ImVec2(left, top), ImVec2(left + line, bottom), ink);
    dl->AddRectFilled(ImVec2(cx - cap, top - std::floor(0.5f * line)),
                      ImVec2(cx + cap + 1, top - std::floor(0.5f * line) + line), ink);
    dl->AddRectFilled(ImVec2(cx - cap, bottom - std::floor(0.5f * line)),
                      ImVec2(cx + cap + 1, bottom - std::floor(0.5f * line) + line), ink);
  }
}

}  // namespace farlab::render
