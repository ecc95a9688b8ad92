#include "render/chart_axes.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "render/palette.h"
#include "render/portable_shapes.h"
#include "render/text.h"

namespace farlab::render {

namespace {

double nice_step(double span, int count) {
  const double raw = span / std::max(1, count);
  const double power = decade(raw);
  const double f = raw / power;
  return (f < 1.5 ? 1 : f < 3 ? 2 : f < 7 ? 5 : 10) * power;
}

std::vector<double> ticks_in(double lo, double hi, double step) {
  std::vector<double> out;
  const double eps = 1e-9 * step;
  for (double k = std::ceil((lo - eps) / step); k * step <= hi + eps; ++k) out.push_back(k * step == 0 ? 0 : k * step);
  return out;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

float line_height(const Fonts& fonts, TextRole role) { return std::round(1.2f * fonts.px(role)); }

struct Margins {
  float left, right, top, bottom;
};

Margins margins_of(const AxisRange& y, const ChartText& text, const Fonts& fonts) {
  const float tick = std::round(0.35f * fonts.px(TextRole::Tick));
  const float gap = std::round(0.4f * fonts.px(TextRole::Tick));
  float label_width = 0;
  for (double v : y.ticks)
    label_width = std::max(label_width, text_size(fonts, TextRole::Tick, tick_label(v, y.step)).x);
  std::size_t category_lines = 1;
  for (const std::string& c : text.categories) category_lines = std::max(category_lines, lines_of(c).size());
  Margins m;
  m.left = tick + gap + label_width + (text.y_label.empty() ? 0 : gap + line_height(fonts, TextRole::Label));
  m.bottom = tick + gap + category_lines * line_height(fonts, TextRole::Tick) +
             (text.x_label.empty() ? 0 : gap + line_height(fonts, TextRole::Label));
  m.top = text.title.empty() ? 0.5f * fonts.px(TextRole::Tick) : line_height(fonts, TextRole::Strong) + 2 * gap;
  m.right = std::round(0.8f * fonts.px(TextRole::Tick));  // room for the last x tick label's right half
  return m;
}

}  // namespace

AxisRange data_range(double lo, double hi, int count, bool from_zero) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) lo = 0, hi = 1;
  if (from_zero) lo = std::min(lo, 0.0), hi = std::max(hi, 0.0);
  if (hi - lo <= 1e-12 * std::max(1.0, std::fabs(hi))) {  // one value: widen around it
    if (hi == 0)
      hi = 1;
    else
      lo -= 0.5 * std::fabs(lo), hi += 0.5 * std::fabs(hi);
  }
  AxisRange r;
  r.step = nice_step(hi - lo, count);
  r.lo = std::floor(lo / r.step + 1e-9) * r.step;
  r.hi = std::ceil(hi / r.step - 1e-9) * r.step;
  if (r.hi <= r.lo) r.hi = r.lo + r.step;
  r.ticks = ticks_in(r.lo, r.hi, r.step);
  return r;
}

AxisRange exact_range(double lo, double hi, int count) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) lo = 0, hi = 1;
  if (hi <= lo) lo -= 0.5, hi += 0.5;
  AxisRange r;
  r.lo = lo;
  r.hi = hi;
  r.step = nice_step(hi - lo, count);
  r.ticks = ticks_in(lo, hi, r.step);
  return r;
}

std::string tick_label(double value, double step) {
  if (std::fabs(value) < 1e-12 * step) value = 0;
  if (value != 0 && std::fabs(value) < 1e-4) return fmt::format("{:.3g}", value);
  // Episode counts: 250k, 1.5M rather than 250000, 1500000.
  if (std::fabs(value) >= 1e6 && step >= 1e5) return fmt::format("{}M", tick_label(value / 1e6, step / 1e6));
  if (std::fabs(value) >= 1e4 && step >= 1e3) return fmt::format("{}k", tick_label(value / 1e3, step / 1e3));
  // As many digits after the point as the step's decade is below 1 (-k for d x 10^k), counted
  // without a logarithm for the reason decade() gives.
  int decimals = 0;
  for (double power = decade(step); power < 0.5 && decimals < 6; power *= 10) ++decimals;
  std::string s = fmt::format("{:.{}f}", value, decimals);
  if (s.front() == '-') s = "\u2212" + s.substr(1);  // a true minus sign
  return s;
}

double decade(double x) {
  if (!(x >= 1e-300) || !std::isfinite(x)) return 1;
  // 10^k is exact up to 1e22, and 1 / 10^k the double nearest 10^-k, as pow(10, -k) gives it.
  double p = 1;
  if (x >= 1) {
    while (p * 10 <= x) p *= 10;
    return p;
  }
  while (1 / p > x) p *= 10;
  return 1 / p;
}

ImVec2 PlotArea::map(double xv, double yv) const { return {x_pixel(xv), y_pixel(yv)}; }
float PlotArea::x_pixel(double xv) const {
  return static_cast<float>(min.x + (xv - x.lo) / (x.hi - x.lo) * (max.x - min.x));
}
float PlotArea::y_pixel(double yv) const {
  return static_cast<float>(max.y - (yv - y.lo) / (y.hi - y.lo) * (max.y - min.y));
}

PlotArea layout_chart(ImVec2 min, ImVec2 max, const AxisRange& x, const AxisRange& y, const ChartText& text,
                      const Fonts& fonts) {
  const Margins m = margins_of(y, text, fonts);
  PlotArea a;
  a.min = ImVec2(std::round(min.x + m.left), std::round(min.y + m.top));
  a.max =
      ImVec2(std::round(std::max(a.min.x + 1, max.x - m.right)), std::round(std::max(a.min.y + 1, max.y - m.bottom)));
  a.x = x;
  a.y = y;
  if (!text.categories.empty()) {
    a.x.lo = 0;
    a.x.hi = static_cast<double>(text.categories.size());
    a.x.ticks.clear();
  }
  return a;
}

void draw_chart_axes(ImDrawList* dl, const PlotArea& a, ImVec2 min, const ChartText& text, const Fonts& fonts) {
  const float tick = std::round(0.35f * fonts.px(TextRole::Tick));
  const float gap = std::round(0.4f * fonts.px(TextRole::Tick));
  const ImU32 ink = im(palette::kInk), grid = im(palette::kChartGrid), frame = im(palette::kFrame);
  const float line = std::max(1.0f, std::round(fonts.px(TextRole::Tick) / 16));

  if (!text.title.empty())
    draw_text(dl, fit_role(fonts, TextRole::Strong, std::span(&text.title, 1), a.max.x - min.x), TextRole::Strong,
              ImVec2(0.5f * (a.min.x + a.max.x), min.y), ink, text.title, Align::Centre);

  // Grid lines first, under the data the caller draws next.
  for (double v : a.y.ticks) {
    const float y = std::round(a.y_pixel(v));
    dl->AddRectFilled(ImVec2(a.min.x, y), ImVec2(a.max.x, y + line), grid);
    dl->AddRectFilled(ImVec2(a.min.x - tick, y), ImVec2(a.min.x, y + line), frame);
    draw_text(dl, fonts, TextRole::Tick, ImVec2(a.min.x - tick - gap, y + 0.5f * line), ink, tick_label(v, a.y.step),
              Align::End, Align::Centre);
  }
  const float label_top = a.max.y + tick + gap;
  for (double v : a.x.ticks) {
    const float x = std::round(a.x_pixel(v));
    dl->AddRectFilled(ImVec2(x, a.min.y), ImVec2(x + line, a.max.y), grid);
    dl->AddRectFilled(ImVec2(x, a.max.y), ImVec2(x + line, a.max.y + tick), frame);
    draw_text(dl, fonts, TextRole::Tick, ImVec2(x + 0.5f * line, label_top), ink, tick_label(v, a.x.step),
              Align::Centre);
  }
  std::size_t category_lines = 1;
  // Category labels share one size, shrunk if need be so neighbours never run into each other.
  std::vector<std::string> all_lines;
  for (const std::string& c : text.categories)
    for (const std::string& l : lines_of(c)) all_lines.push_back(l);
  const float slot = text.categories.empty() ? 0 : (a.max.x - a.min.x) / static_cast<float>(text.categories.size());
  const Fonts category_fonts = fit_role(fonts, TextRole::Tick, all_lines, 0.92f * slot);
  for (std::size_t i = 0; i < text.categories.size(); ++i) {
    const float x = a.x_pixel(i + 0.5);
    const auto lines = lines_of(text.categories[i]);
    category_lines = std::max(category_lines, lines.size());
    for (std::size_t l = 0; l < lines.size(); ++l)
      draw_text(dl, category_fonts, TextRole::Tick, ImVec2(x, label_top + l * line_height(fonts, TextRole::Tick)), ink,
                lines[l], Align::Centre);
  }
  if (!text.x_label.empty())
    draw_text(dl, fonts, TextRole::Label,
              ImVec2(0.5f * (a.min.x + a.max.x), label_top + category_lines * line_height(fonts, TextRole::Tick) + gap),
              ink, text.x_label, Align::Centre);
  if (!text.y_label.empty())
    draw_text_upward(dl, fonts, TextRole::Label,
                     ImVec2(min.x + 0.5f * line_height(fonts, TextRole::Label), 0.5f * (a.min.y + a.max.y)), ink,
                     text.y_label);
  // The frame: left and bottom axes drawn dark, top and right light.
  add_rect(dl, a.min, ImVec2(a.max.x + line, a.max.y + line), im(palette::kGrid), 0, line);
  dl->AddRectFilled(ImVec2(a.min.x - line, a.min.y), ImVec2(a.min.x, a.max.y + line), frame);
  dl->AddRectFilled(ImVec2(a.min.x - line, a.max.y), ImVec2(a.max.x + line, a.max.y + line), frame);
}

}  // namespace farlab::render
