#include "render/scene_figure.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "render/marks.h"
#include "render/palette.h"
#include "render/record_view.h"
#include "render/portable_shapes.h"
#include "render/text.h"

namespace farlab::render {

namespace {

float margin_of(ImVec2 min, ImVec2 max) { return std::round(0.035f * std::min(max.x - min.x, max.y - min.y)); }
float line_of(const Fonts& fonts, TextRole role) { return std::round(1.25f * fonts.px(role)); }

std::string title_of(const Field& field, std::string_view planner) {
  const Scenario& s = field.scenario();
  std::string title = s.name.empty() ? fmt::format("{}\u00d7{} field", s.width, s.height) : s.name;
  if (!planner.empty()) title += fmt::format(" \u2014 {}", planner);
  return title;
}

std::string field_summary(const Field& field) {
  const Scenario& s = field.scenario();
  const auto count = [](std::size_t n, const char* one, const char* many) {
    return fmt::format("{} {}", n, n == 1 ? one : many);
  };
  return fmt::format("{}\u00d7{} field{} \u00b7 {} (HR {}, MR {}, LR {}) \u00b7 {} \u00b7 {}", s.width, s.height,
                     s.no_fly.empty() ? "" : fmt::format(" ({} cells to fly)", field.area()),
                     count(field.poi_count(), "PoI", "PoIs"), field.count(Risk::High), field.count(Risk::Moderate),
                     field.count(Risk::Low), count(s.fires.size(), "fire", "fires"),
                     count(s.obstacles.size(), "obstacle", "obstacles"));
}

std::string metrics_summary(const Metrics& m) {
  return fmt::format("CR {:.2f} \u00b7 SR {:.2f} \u00b7 EC {:.2f} \u00b7 {} step{} \u00b7 {} collision{}", m.coverage,
                     m.safety, m.energy, m.steps, m.steps == 1 ? "" : "s", m.collisions, m.collisions == 1 ? "" : "s");
}

std::string end_text(EpisodeEnd end) {
  switch (end) {
    case EpisodeEnd::Landed: return " \u00b7 landed";
    case EpisodeEnd::BatteryExhausted: return " \u00b7 battery exhausted";
    case EpisodeEnd::StepCap: return " \u00b7 step cap";
    case EpisodeEnd::Collision: return " \u00b7 ended by a collision";
    case EpisodeEnd::Running: break;
  }
  return " \u00b7 did not land";
}

// How the flight ended, after the metrics of a finished episode: the lone UAV's end, or how
// many of a fleet's UAVs landed and were lost.
template <class Record>
std::string ending_of(const Record& r, int k) {
  using namespace record_view;
  if (uav_count(r) == 1) return end_text(end_at(r, k, 0));
  int landed = 0, lost = 0;
  for (int u = 0; u < uav_count(r); ++u) {
    landed += end_at(r, k, u) == EpisodeEnd::Landed;
    lost += fate_of(end_at(r, k, u)) == UavFate::Lost;
  }
  std::string text = fmt::format(" \u00b7 {} of {} UAVs landed", landed, uav_count(r));
  if (lost > 0) text += fmt::format(" \u00b7 {} lost", lost);
  return text;
}

// A battery: a body with a terminal, filled to the charge left, green turning red below 30%;
// its terminal's right edge at `right`, centred on the line at height `mid`.
void draw_battery(ImDrawList* dl, float right, float mid, float w, float charge, float px) {
  const float h = std::round(0.95f * px), nub = std::round(0.25f * px);
  const ImVec2 body_max(right - nub, std::round(mid + 0.5f * h)), body_min(body_max.x - w, std::round(mid - 0.5f * h));
  const Rgb fill =
      charge > 0.3f ? palette::kBatteryFull : mix(palette::kBatteryLow, palette::kBatteryFull, charge / 0.3f);
  const float inset = std::max(2.0f, std::round(0.14f * px));
  dl->AddRectFilled(ImVec2(body_min.x + inset, body_min.y + inset),
                    ImVec2(body_min.x + inset + (w - 2 * inset) * charge, body_max.y - inset), im(fill));
  add_rect(dl, body_min, body_max, im(palette::kInk), 0.15f * px, std::max(1.5f, 0.09f * px));
  dl->AddRectFilled(ImVec2(body_max.x, mid - 0.25f * h), ImVec2(body_max.x + nub, mid + 0.25f * h), im(palette::kInk));
}

void draw_status(ImDrawList* dl, ImVec2 min, ImVec2 max, float y, const PlaybackStatus& s, const Fonts& fonts) {
  const float px = fonts.px(TextRole::Label);
  const float mid = y + 0.5f * line_of(fonts, TextRole::Strong);
  const std::string step = fmt::format("Step {} / {}", s.step, s.steps);
  draw_text(dl, fonts, TextRole::Strong, ImVec2(min.x, mid), im(palette::kInk), step, Align::Start, Align::Centre);
  draw_text(dl, fonts, TextRole::Label, ImVec2(min.x + text_size(fonts, TextRole::Strong, step).x + 1.5f * px, mid),
            im(palette::kInk),
            s.lost ? fmt::format("Rescued {} / {} \u00b7 Lost {}", s.rescued, s.pois, *s.lost)
                   : fmt::format("Rescued {} / {}", s.rescued, s.pois),
            Align::Start, Align::Centre);
  const float nub = std::round(0.25f * px);
  if (s.uavs.size() == 1) {
    const float w = std::round(5 * px);
    const float charge = static_cast<float>(std::clamp(s.uavs[0].battery, 0.0, 1.0));
    draw_battery(dl, max.x, mid, w, charge, px);
    draw_text(dl, fonts, TextRole::Label, ImVec2(max.x - nub - w - 0.5f * px, mid), im(palette::kInk),
              fmt::format("Battery {:.0f}%", 100 * charge), Align::End, Align::Centre);
    return;
  }
  // A fleet: from the right, per UAV its number's badge and its battery, or what became of it.
  const float w = std::round(2.4f * px), badge = std::round(1.2f * px);
  float x = max.x;
  for (int u = static_cast<int>(s.uavs.size()) - 1; u >= 0; --u) {
    const UavGauge& g = s.uavs[u];
    if (g.fate == UavFate::Flying) {
      draw_battery(dl, x, mid, w, static_cast<float>(std::clamp(g.battery, 0.0, 1.0)), px);
      x -= w + nub;
    } else {
      const std::string word = g.fate == UavFate::Landed ? "landed" : "lost";
      draw_text(dl, fonts, TextRole::Label, ImVec2(x, mid), im(palette::kMutedInk), word, Align::End, Align::Centre);
      x -= text_size(fonts, TextRole::Label, word).x;
    }
    const float size = badge / 0.42f;  // the marker square whose number's disc is `badge` across
    const float cx = x - 0.25f * px - 0.5f * badge;
    draw_uav_number(dl, ImVec2(cx - 0.80f * size, mid - 0.20f * size), size, u, fonts);
    x -= 0.25f * px + badge + 0.9f * px;
  }
}

}  // namespace

SceneFigureLayout layout_scene_figure(ImVec2 min, ImVec2 max, const SceneFigure& figure, const Fonts& fonts) {
  SceneFigureLayout l;
  const float margin = margin_of(min, max);
  const float gap = std::round(0.6f * fonts.px(TextRole::Label));
  float y = min.y + margin;
  l.title_y = y;
  y += line_of(fonts, TextRole::Title);
  l.subtitle_y = y;
  y += line_of(fonts, TextRole::Label);
  if (figure.status) {
    y += 0.5f * gap;
    l.status_y = y;
    y += line_of(fonts, TextRole::Strong);
  }
  y += gap;
  const float width = max.x - min.x - 2 * margin;
  l.legend_size = legend_size(figure.legend, width, fonts);
  const float room = std::max(l.legend_size.y, legend_size(figure.legend_room, width, fonts).y);
  const float legend_top = max.y - margin - room;
  l.field = fit_field(ImVec2(min.x + margin, y), ImVec2(max.x - margin, legend_top - (figure.legend.empty() ? 0 : gap)),
                      figure.scene.field->width(), figure.scene.field->height());
  // The legend sits just under the field, centred on it.
  l.legend_min = ImVec2(std::round(l.field.origin.x + 0.5f * (l.field.max().x - l.field.origin.x - l.legend_size.x)),
                        std::round(l.field.max().y + gap));
  l.legend_min.x =
      std::clamp(l.legend_min.x, min.x + margin, std::max(min.x + margin, max.x - margin - l.legend_size.x));
  return l;
}

void draw_scene_figure(ImDrawList* dl, ImVec2 min, ImVec2 max, const SceneFigure& figure, const Fonts& fonts,
                       bool background) {
  const SceneFigureLayout l = layout_scene_figure(min, max, figure, fonts);
  if (background) dl->AddRectFilled(min, max, im(palette::kPaper));
  const float cx = 0.5f * (min.x + max.x);
  const float room = max.x - min.x - 2 * margin_of(min, max);
  // A long scenario name or a narrow picture: the line shrinks rather than runs off the edge.
  draw_text(dl, fit_role(fonts, TextRole::Title, std::span(&figure.title, 1), room), TextRole::Title,
            ImVec2(cx, l.title_y), im(palette::kInk), figure.title, Align::Centre);
  draw_text(dl, fit_role(fonts, TextRole::Label, std::span(&figure.subtitle, 1), room), TextRole::Label,
            ImVec2(cx, l.subtitle_y), im(palette::kMutedInk), figure.subtitle, Align::Centre);
  if (figure.status) {
    const float margin = margin_of(min, max);
    draw_status(dl, ImVec2(min.x + margin, min.y), ImVec2(max.x - margin, max.y), l.status_y, *figure.status, fonts);
  }
  draw_scene(dl, l.field, figure.scene, fonts, false);  // on the figure's paper already
  draw_legend(dl, l.legend_min, max.x - min.x - 2 * margin_of(min, max), figure.legend, fonts);
}

const Image& render_scene_figure(FrameRenderer& renderer, const SceneFigure& figure) {
  return renderer.render([&](ImDrawList* dl, ImVec2 size, const Fonts& fonts) {
    draw_scene_figure(dl, ImVec2(0, 0), size, figure, fonts, false);  // cleared to paper
  });
}

namespace {

template <class Record>
SceneFigure figure_of(const Field& field, const Record& episode, std::string_view planner) {
  SceneFigure f;
  f.scene = record_view::scene_at(field, episode);
  const bool flown = !episode.actions.empty();
  f.title = title_of(field, flown ? planner : std::string_view());
  if (!flown) {
    f.subtitle = field_summary(field);
  } else {
    f.subtitle = metrics_summary(record_view::metrics_at(episode, episode.steps())) + ending_of(episode, episode.steps());
    for (Flight& flight : f.scene.flights)
      if (flight.fate == UavFate::Landed) flight.uav.reset();
  }
  f.legend = scene_legend(f.scene);
  return f;
}

template <class Record>
SceneFigure frame_of(const Field& field, const Record& episode, std::string_view planner, int step) {
  using namespace record_view;
  if (episode.states.empty()) return frame_of(field, start_of(field, episode), planner, step);
  SceneFigure f;
  const int steps = episode.steps();
  step = std::clamp(step, 0, steps);
  f.scene = scene_at(field, episode, step);
  f.title = title_of(field, planner);
  f.subtitle = metrics_summary(metrics_at(episode, step)) + (step == steps ? ending_of(episode, step) : "");
  // The legend of this step: the PoIs by their class now, those lost so far, the path 0 -> step.
  f.legend = scene_legend(f.scene);
  f.legend_room = scene_legend(scene_at(field, episode));
  PlaybackStatus& status = f.status.emplace();
  status.step = step;
  status.steps = steps;
  status.uavs.clear();
  for (int u = 0; u < uav_count(episode); ++u)
    status.uavs.push_back({battery_at(episode, step, u) / field.params().CE, fate_of(end_at(episode, step, u))});
  status.rescued = static_cast<int>(
      std::count_if(f.scene.rescue_step.begin(), f.scene.rescue_step.end(), [](int at) { return at >= 0; }));
  status.pois = field.poi_count();
  if (field.dynamic()) status.lost = world_at(episode, step).lost_count;
  return f;
}

}  // namespace

SceneFigure episode_figure(const Field& field, const EpisodeRecord& episode, std::string_view planner) {
  return figure_of(field, episode, planner);
}

SceneFigure fleet_figure(const Field& field, const FleetRecord& episode, std::string_view planner) {
  return figure_of(field, episode, planner);
}

SceneFigure episode_frame(const Field& field, const EpisodeRecord& episode, std::string_view planner, int step) {
  return frame_of(field, episode, planner, step);
}

SceneFigure fleet_frame(const Field& field, const FleetRecord& episode, std::string_view planner, int step) {
  return frame_of(field, episode, planner, step);
}

}  // namespace farlab::render
