#include "render/legend.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "render/marks.h"
#include "render/portable_shapes.h"
#include "render/text.h"
#include "sim/world.h"

namespace farlab::render {

namespace {

struct LegendMetrics {
  float px, swatch, gap, spacing, pad, row;
};

LegendMetrics metrics_of(const Fonts& fonts) {
  const float px = fonts.px(TextRole::Label);
  return {px,
          std::round(1.35f * px),
          std::round(0.45f * px),
          std::round(1.1f * px),
          std::round(0.6f * px),
          std::round(1.6f * px)};
}

float swatch_width(LegendSymbol s, const LegendMetrics& m) {
  switch (s) {
    case LegendSymbol::Path:
    case LegendSymbol::Line:
    case LegendSymbol::FaintLine:
    case LegendSymbol::ArrivalHeat:
    case LegendSymbol::ForecastHeat:
    case LegendSymbol::ValueHeat: return std::round(2.2f * m.swatch);
    default: return m.swatch;
  }
}

float item_width(const LegendItem& item, const LegendMetrics& m, const Fonts& fonts) {
  return swatch_width(item.symbol, m) + m.gap + text_size(fonts, TextRole::Label, item.label).x;
}

// Entries per row, filled greedily to the width.
std::vector<std::vector<std::size_t>> wrap(std::span<const LegendItem> items, float room, const LegendMetrics& m,
                                           const Fonts& fonts) {
  std::vector<std::vector<std::size_t>> rows;
  float x = 0;
  for (std::size_t i = 0; i < items.size(); ++i) {
    const float w = item_width(items[i], m, fonts);
    if (rows.empty() || (x + m.spacing + w > room && !rows.back().empty())) {
      rows.emplace_back();
      x = -m.spacing;
    }
    rows.back().push_back(i);
    x += m.spacing + w;
  }
  return rows;
}

// As few rows as fit the width, then as narrow as those rows allow: rows of even length
// rather than a full one and a stub.
std::vector<std::vector<std::size_t>> rows_of(std::span<const LegendItem> items, float max_width,
                                              const LegendMetrics& m, const Fonts& fonts) {
  const float room = max_width - 2 * m.pad;
  const std::size_t count = wrap(items, room, m, fonts).size();
  float lo = 0, hi = room;
  for (const LegendItem& item : items) lo = std::max(lo, item_width(item, m, fonts));
  if (lo >= hi) return wrap(items, room, m, fonts);
  for (int i = 0; i < 24; ++i) {
    const float mid = 0.5f * (lo + hi);
    (wrap(items, mid, m, fonts).size() <= count ? hi : lo) = mid;
  }
  return wrap(items, hi, m, fonts);
}

void draw_swatch(ImDrawList* dl, const LegendItem& item, ImVec2 min, float w, const LegendMetrics& m,
                 const Fonts& fonts) {
  const float s = m.swatch;
  const ImVec2 mid(min.x + 0.5f * w, min.y + 0.5f * s);
  switch (item.symbol) {
    case LegendSymbol::Fire: draw_fire(dl, min, s); break;
    case LegendSymbol::Obstacle: draw_obstacle(dl, min, s); break;
    case LegendSymbol::Base: draw_base(dl, min, s); break;
    case LegendSymbol::NoFly: draw_no_fly(dl, min, s); break;
    case LegendSymbol::HighRiskPoi: draw_poi(dl, min, s, Risk::High, false, {}, fonts); break;
    case LegendSymbol::ModerateRiskPoi: draw_poi(dl, min, s, Risk::Moderate, false, {}, fonts); break;
    case LegendSymbol::LowRiskPoi: draw_poi(dl, min, s, Risk::Low, false, {}, fonts); break;
    case LegendSymbol::Rescued: {
      // A neutral disc: the ring and the number say "rescued at this step", whatever the class.
      const ImVec2 c(min.x + 0.5f * s, min.y + 0.5f * s);
      add_circle(dl, c, 0.41f * s, im(palette::kRescuedRing), 32, std::max(1.5f, 0.065f * s));
      add_circle_filled(dl, c, 0.30f * s, im(palette::kMutedInk), 32);
      Fonts small = fonts;
      small.size[static_cast<int>(TextRole::Strong)] = 0.36f * s;
      draw_text(dl, small, TextRole::Strong, c, im(0xFFFFFF), "n", Align::Centre, Align::Centre);
      break;
    }
    case LegendSymbol::Path: {
      const float t = std::max(2.0f, 0.12f * s);
      const int pieces = 12;
      for (int i = 0; i < pieces; ++i) {
        const float x0 = min.x + w * i / pieces, x1 = min.x + w * (i + 1) / pieces;
        add_line(dl, ImVec2(x0, mid.y), ImVec2(x1 + 0.5f, mid.y), im(path_color((i + 0.5f) / pieces, item.uav)), t);
      }
      draw_arrowhead(dl, ImVec2(min.x + 0.62f * w, mid.y), ImVec2(1, 0), 0.42f * s, 0.38f * s,
                     im(path_color(0.6f, item.uav)));
      break;
    }
    case LegendSymbol::Collision: draw_collision(dl, ImVec2(min.x + 0.5f * s, mid.y), 1.6f * s); break;
    case LegendSymbol::Uav: draw_uav(dl, min, s, kUavColors[item.uav].body); break;
    case LegendSymbol::LostUav: draw_lost_uav(dl, min, s); break;
    case LegendSymbol::GreedyArrow: {
      const ImU32 c = im(palette::kArrow);
      add_line(dl, ImVec2(min.x + 0.1f * s, mid.y), ImVec2(min.x + 0.6f * s, mid.y), c, std::max(1.5f, 0.08f * s));
      draw_arrowhead(dl, ImVec2(min.x + 0.92f * s, mid.y), ImVec2(1, 0), 0.38f * s, 0.4f * s, c);
      break;
    }
    case LegendSymbol::ValueHeat:
      dl->AddRectFilledMultiColor(min, ImVec2(min.x + w, min.y + s), im(palette::kValueLow), im(palette::kValueHigh),
                                  im(palette::kValueHigh), im(palette::kValueLow));
      add_rect(dl, min, ImVec2(min.x + w, min.y + s), im(palette::kGrid));
      break;
    case LegendSymbol::LostPoi: draw_lost_poi(dl, min, s); break;
    case LegendSymbol::ArrivalHeat:
      dl->AddRectFilledMultiColor(min, ImVec2(min.x + w, min.y + s), im(palette::kArrivalSoon),
                                  im(palette::kArrivalLate), im(palette::kArrivalLate), im(palette::kArrivalSoon));
      add_rect(dl, min, ImVec2(min.x + w, min.y + s), im(palette::kGrid));
      break;
    case LegendSymbol::ForecastHeat:
      dl->AddRectFilledMultiColor(min, ImVec2(min.x + w, min.y + s), im(palette::kForecastFire, 0),
                                  im(palette::kForecastFire), im(palette::kForecastFire),
                                  im(palette::kForecastFire, 0));
      add_rect(dl, min, ImVec2(min.x + w, min.y + s), im(palette::kGrid));
      break;
    case LegendSymbol::LostChance:
      // A neutral disc, as for rescues: the ring is the same for every class.
      add_circle_filled(dl, ImVec2(min.x + 0.5f * s, min.y + 0.5f * s), 0.30f * s, im(palette::kMutedInk), 32);
      draw_lost_chance(dl, min, s, 0.4, fonts);
      break;
    case LegendSymbol::Bar:
      dl->AddRectFilled(ImVec2(min.x, min.y + 0.1f * s), ImVec2(min.x + s, min.y + 0.9f * s), im(item.color));
      break;
    case LegendSymbol::Line:
      add_line(dl, ImVec2(min.x, mid.y), ImVec2(min.x + w, mid.y), im(item.color), std::max(2.0f, 0.16f * s));
      break;
    case LegendSymbol::FaintLine:
      add_line(dl, ImVec2(min.x, mid.y), ImVec2(min.x + w, mid.y), im(item.color, 90), std::max(1.0f, 0.07f * s));
      break;
  }
}

}  // namespace

std::vector<LegendItem> scene_legend(const Scene& scene) {
  const Field& field = *scene.field;
  std::vector<LegendItem> items;
  if (!field.scenario().fires.empty()) items.push_back({LegendSymbol::Fire, "Fire"});
  if (!field.scenario().obstacles.empty()) items.push_back({LegendSymbol::Obstacle, "Obstacle"});
  items.push_back({LegendSymbol::Base, "Base station"});
  if (!field.scenario().no_fly.empty()) items.push_back({LegendSymbol::NoFly, "No-fly (outside the area)"});
  constexpr std::array<LegendSymbol, kRiskCount> symbol = {LegendSymbol::HighRiskPoi, LegendSymbol::ModerateRiskPoi,
                                                           LegendSymbol::LowRiskPoi};
  // On a dynamic field the classes and losses of the state shown: they change as the fire spreads.
  const bool now = scene.state && field.dynamic();
  std::array<int, kRiskCount> count{};
  int lost = 0;
  for (int p = 0; p < field.poi_count(); ++p) {
    if (now && scene.state->lost.contains(p))
      ++lost;
    else
      ++count[static_cast<int>(now ? poi_risk(field, *scene.state, p) : field.pois()[p].risk)];
  }
  for (Risk r : kAllRisks)
    if (const int n = count[static_cast<int>(r)]; n > 0)
      items.push_back({symbol[static_cast<int>(r)], std::string(risk_name(r)) + " PoI (" + std::to_string(n) + ")"});
  if (lost > 0) items.push_back({LegendSymbol::LostPoi, "Lost to the fire (" + std::to_string(lost) + ")"});
  if (std::any_of(scene.rescue_step.begin(), scene.rescue_step.end(), [](int s) { return s >= 0; }))
    items.push_back({LegendSymbol::Rescued, scene.number_rescues ? "Rescued (step n)" : "Rescued"});
  const auto& flights = scene.flights;
  const std::size_t steps = flights.empty() ? 0 : flights.front().path.size() - 1;
  if (flights.size() == 1) {
    if (steps > 0) items.push_back({LegendSymbol::Path, "Path, step 0 \u2192 " + std::to_string(steps)});
  } else {
    for (int u = 0; u < static_cast<int>(flights.size()); ++u)
      items.push_back({LegendSymbol::Path, "UAV " + std::to_string(u), 0, u});
  }
  if (!scene.collisions.empty()) items.push_back({LegendSymbol::Collision, "Collision"});
  if (flights.size() == 1 && flights.front().uav) items.push_back({LegendSymbol::Uav, "UAV"});
  if (std::any_of(flights.begin(), flights.end(), [](const Flight& f) { return f.uav && f.fate == UavFate::Lost; }))
    items.push_back({LegendSymbol::LostUav, "Lost UAV"});
  if (scene.overlay && !scene.overlay->greedy.empty()) items.push_back({LegendSymbol::GreedyArrow, "Greedy action"});
  if (scene.overlay)
    if (const auto range = value_range(*scene.overlay)) {
      char text[96];
      std::snprintf(text, sizeof text, "Value %.3g \u2013 %.3g", range->first, range->second);
      items.push_back({LegendSymbol::ValueHeat, text});
    }
  if (scene.arrival)
    if (const auto range = arrival_range(arrival_steps(field)))
      items.push_back({LegendSymbol::ArrivalHeat, "Catches fire after step n (" + std::to_string(range->first) +
                                                      " \u2192 " + std::to_string(range->second) + ")"});
  if (scene.forecast) {
    const int ticks = scene.forecast->ticks;
    const std::string steps =
        field.dynamic() ? " (" + std::to_string(ticks * field.tick_every()) + " steps)" : std::string();
    items.push_back({LegendSymbol::ForecastHeat, "Chance of fire within " + std::to_string(ticks) + " ticks" + steps +
                                                     ": clear 0 \u2192 deep red 1"});
    const std::vector<double>& lost = scene.forecast->lost;
    if (std::any_of(lost.begin(), lost.end(), [](double p) { return std::isfinite(p); }))
      items.push_back({LegendSymbol::LostChance, "Chance a PoI is lost by then (ring, %; " +
                                                     std::to_string(scene.forecast->members) + " members)"});
  }
  return items;
}

ImVec2 legend_size(std::span<const LegendItem> items, float max_width, const Fonts& fonts) {
  if (items.empty()) return {0, 0};
  const LegendMetrics m = metrics_of(fonts);
  float widest = 0;
  const auto rows = rows_of(items, max_width, m, fonts);
  for (const auto& row : rows) {
    float w = -m.spacing;
    for (std::size_t i : row) w += m.spacing + item_width(items[i], m, fonts);
    widest = std::max(widest, w);
  }
  return {std::ceil(widest + 2 * m.pad), std::ceil(rows.size() * m.row - (m.row - m.swatch) + 2 * m.pad)};
}

void draw_legend(ImDrawList* dl, ImVec2 min, float max_width, std::span<const LegendItem> items, const Fonts& fonts) {
  if (items.empty()) return;
  const LegendMetrics m = metrics_of(fonts);
  const ImVec2 size = legend_size(items, max_width, fonts);
  add_rect(dl, ImVec2(min.x + 0.5f, min.y + 0.5f), ImVec2(min.x + size.x - 0.5f, min.y + size.y - 0.5f),
           im(palette::kLegendBox), 0, 1.0f);
  float y = min.y + m.pad;
  for (const auto& row : rows_of(items, max_width, m, fonts)) {
    float x = min.x + m.pad;
    for (std::size_t i : row) {
      const float w = swatch_width(items[i].symbol, m);
      draw_swatch(dl, items[i], ImVec2(x, y), w, m, fonts);
      x += w + m.gap;
      draw_text(dl, fonts, TextRole::Label, ImVec2(x, y + 0.5f * m.swatch), im(palette::kInk), items[i].label,
                Align::Start, Align::Centre);
      x += text_size(fonts, TextRole::Label, items[i].label).x + m.spacing;
    }
    y += m.row;
  }
}

}  // namespace farlab::render
