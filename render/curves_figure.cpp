#include "render/curves_figure.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>

#include "render/legend.h"
#include "render/palette.h"
#include "render/portable_shapes.h"
#include "render/text.h"

namespace farlab::render {

namespace {

constexpr Rgb kSeries = 0x2166AC;

std::vector<LegendItem> curve_legend(int window, bool banded) {
  return {{LegendSymbol::FaintLine, banded ? "per episode (10\u201390% band)" : "per episode", kSeries},
          {LegendSymbol::Line, fmt::format("moving mean of {} episode{}", window, window == 1 ? "" : "s"), kSeries}};
}

std::pair<double, double> finite_range(const std::vector<double>& v) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (double x : v)
    if (std::isfinite(x)) lo = std::min(lo, x), hi = std::max(hi, x);
  return {lo, hi};
}

// A series as a polyline. With more points than pixel columns, the raw series is drawn as
// each column's 10-90% range of values, a band that shows the spread without being all
// outliers, and a line as each column's mean.
void draw_series(ImDrawList* dl, const PlotArea& a, const std::vector<double>& xs, const std::vector<double>& ys,
                 ImU32 color, float thickness, bool band) {
  const std::size_t n = std::min(xs.size(), ys.size());
  const int columns = std::max(1, static_cast<int>(a.max.x - a.min.x));
  if (band) {
    // The values bucketed by pixel column into one array (a counting sort): a training of
    // 500000 episodes is drawn live in the window, where a vector per column would cost more
    // than the frame.
    const auto column_of = [&](std::size_t i) {
      return std::clamp(static_cast<int>(a.x_pixel(xs[i]) - a.min.x), 0, columns - 1);
    };
    std::vector<std::size_t> start(columns + 1, 0);
    for (std::size_t i = 0; i < n; ++i)
      if (std::isfinite(ys[i])) ++start[column_of(i) + 1];
    for (int c = 0; c < columns; ++c) start[c + 1] += start[c];
    std::vector<double> bucketed(start[columns]);
    std::vector<std::size_t> fill(start.begin(), start.end() - 1);
    for (std::size_t i = 0; i < n; ++i)
      if (std::isfinite(ys[i])) bucketed[fill[column_of(i)]++] = ys[i];
    for (int c = 0; c < columns; ++c) {
      const std::span<double> v(bucketed.data() + start[c], start[c + 1] - start[c]);
      if (v.empty()) continue;
      const auto quantile = [&](double q) {
        auto at = v.begin() + static_cast<std::ptrdiff_t>(q * static_cast<double>(v.size() - 1) + 0.5);
        std::nth_element(v.begin(), at, v.end());
        return *at;
      };
      const double lo = quantile(0.1), hi = quantile(0.9);
      dl->AddRectFilled(ImVec2(a.min.x + c, a.y_pixel(hi) - 0.5f * thickness),
                        ImVec2(a.min.x + c + 1, a.y_pixel(lo) + 0.5f * thickness), color);
    }
    return;
  }
  // ImGui indexes one primitive's vertices with 16 bits: polylines go in pieces.
  constexpr std::size_t kPiece = 4000;
  std::vector<ImVec2> points;
  const auto flush = [&] {
    for (std::size_t start = 0; start + 1 < points.size(); start += kPiece - 1) {
      const std::size_t count = std::min(kPiece, points.size() - start);
      add_polyline(dl, std::span<const ImVec2>(points.data() + start, count), color, false, thickness);
    }
    points.clear();
  };
  if (n > static_cast<std::size_t>(columns)) {
    // More points than pixels: the mean of each pixel column (the line is smooth already).
    std::vector<double> sx(columns, 0), sy(columns, 0), count(columns, 0);
    for (std::size_t i = 0; i < n; ++i) {
      if (!std::isfinite(ys[i])) continue;
      const int c = std::clamp(static_cast<int>(a.x_pixel(xs[i]) - a.min.x), 0, columns - 1);
      sx[c] += xs[i], sy[c] += ys[i], count[c] += 1;
    }
    for (int c = 0; c < columns; ++c)
      if (count[c] > 0) points.push_back(a.map(sx[c] / count[c], sy[c] / count[c]));
    flush();
    return;
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(ys[i])) {
      flush();
      continue;
    }
    points.push_back(a.map(xs[i], ys[i]));
  }
  flush();
}

}  // namespace

int smoothing_window(std::size_t episodes) {
  // 1% of the episodes, rounded down to 1, 2 or 5 times a power of ten; at least 5 from 50 episodes on.
  const double target = std::max(1.0, 0.01 * static_cast<double>(episodes));
  const double power = decade(target);
  const double f = target / power;
  int w = static_cast<int>(std::lround((f >= 5 ? 5 : f >= 2 ? 2 : 1) * power));
  if (episodes >= 50) w = std::max(w, 5);
  return w;
}

std::vector<double> moving_mean(const std::vector<double>& values, int window) {
  const std::size_t n = values.size();
  std::vector<double> sum(n + 1, 0), count(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const bool ok = std::isfinite(values[i]);
    sum[i + 1] = sum[i] + (ok ? values[i] : 0);
    count[i + 1] = count[i] + (ok ? 1 : 0);
  }
  std::vector<double> out(n, std::numeric_limits<double>::quiet_NaN());
  const std::size_t before = static_cast<std::size_t>(std::max(1, window) / 2);
  const std::size_t after = static_cast<std::size_t>(std::max(1, window)) - before;  // the entry itself included
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t lo = i >= before ? i - before : 0, hi = std::min(n, i + after);
    if (count[hi] > count[lo]) out[i] = (sum[hi] - sum[lo]) / (count[hi] - count[lo]);
  }
  return out;
}

CurvesLayout layout_curves_figure(ImVec2 min, ImVec2 max, const CurveTable& table, const std::string& title,
                                  const Fonts& fonts) {
  CurvesLayout l;
  l.window = smoothing_window(table.rows());
  // More episodes than a panel has pixel columns (about 40% of the figure's width): a band.
  l.banded = static_cast<float>(table.rows()) > 0.4f * (max.x - min.x);
  const float margin = std::round(0.025f * std::min(max.x - min.x, max.y - min.y));
  const float gap = std::round(0.8f * fonts.px(TextRole::Label));
  float y = min.y + margin;
  l.title_y = y;
  if (!title.empty()) y += std::round(1.3f * fonts.px(TextRole::Title));
  const auto legend = curve_legend(l.window * table.episodes_per_row, l.banded);
  l.legend_size = legend_size(legend, max.x - min.x - 2 * margin, fonts);
  l.legend_min = ImVec2(std::round(0.5f * (min.x + max.x - l.legend_size.x)), y);
  y += l.legend_size.y + gap;

  const bool poi_reward = table.find("reward_poi") != nullptr;
  const std::array<std::pair<std::string, ChartText>, 4> panels = {{
      {"steps", {"(a) Flight steps", "Episode", "Steps", {}}},
      {"collisions", {"(b) Collisions", "Episode", "Collisions", {}}},
      {poi_reward ? "reward_poi" : "reward", {poi_reward ? "(c) PoI reward" : "(c) Reward", "Episode", "Reward", {}}},
      {"visited", {"(d) PoIs visited", "Episode", "PoIs", {}}},
  }};
  const std::vector<double>& episodes = *table.find("episode");
  const auto [e_lo, e_hi] = finite_range(episodes);
  const float cell_w = 0.5f * (max.x - min.x - 2 * margin - gap), cell_h = 0.5f * (max.y - margin - y - gap);
  for (int i = 0; i < 4; ++i) {
    CurvePanel& p = l.panels[i];
    p.column = panels[i].first;
    p.text = panels[i].second;
    const auto [lo, hi] = finite_range(*table.find(p.column));
    const ImVec2 pmin(min.x + margin + (i % 2) * (cell_w + gap), y + (i / 2) * (cell_h + gap));
    p.min = pmin;
    p.area = layout_chart(pmin, ImVec2(pmin.x + cell_w, pmin.y + cell_h), exact_range(e_lo, e_hi, 6),
                          data_range(lo, hi, 5), p.text, fonts);
  }
  return l;
}

void draw_curves_figure(ImDrawList* dl, ImVec2 min, ImVec2 max, const CurveTable& table, const std::string& title,
                        const Fonts& fonts, bool background) {
  const CurvesLayout l = layout_curves_figure(min, max, table, title, fonts);
  if (background) dl->AddRectFilled(min, max, im(palette::kPaper));
  if (!title.empty())
    draw_text(dl, fonts, TextRole::Title, ImVec2(0.5f * (min.x + max.x), l.title_y), im(palette::kInk), title,
              Align::Centre);
  const auto legend = curve_legend(l.window * table.episodes_per_row, l.banded);
  draw_legend(dl, l.legend_min, l.legend_size.x + 1, legend, fonts);
  const std::vector<double>& episodes = *table.find("episode");
  const float bold = std::max(2.0f, std::round(0.13f * fonts.px(TextRole::Label)));
  for (const CurvePanel& p : l.panels) {
    draw_chart_axes(dl, p.area, p.min, p.text, fonts);
    const std::vector<double>& values = *table.find(p.column);
    dl->PushClipRect(p.area.min, ImVec2(p.area.max.x + 1, p.area.max.y + 1), true);
    draw_series(dl, p.area, episodes, values, im(kSeries, 80), std::max(1.0f, 0.4f * bold), l.banded);
    draw_series(dl, p.area, episodes, moving_mean(values, l.window), im(kSeries), bold, false);
    dl->PopClipRect();
  }
}

}  // namespace farlab::render
