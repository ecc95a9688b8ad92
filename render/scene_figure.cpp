#include "render/scene_figure.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "render/palette.h"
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

std::string metrics_summary(const Metrics& m, EpisodeEnd end, bool finished) {
  std::string text =
      fmt::format("CR {:.2f} \u00b7 SR {:.2f} \u00b7 EC {:.2f} \u00b7 {} step{} \u00b7 {} collision{}", m.coverage,
                  m.safety, m.energy, m.steps, m.steps == 1 ? "" : "s", m.collisions, m.collisions == 1 ? "" : "s");
  if (finished) {
    switch (end) {
      case EpisodeEnd::Landed: text += " \u00b7 landed"; break;
      case EpisodeEnd::BatteryExhausted: text += " \u00b7 battery exhausted"; break;
      case EpisodeEnd::StepCap: text += " \u00b7 step cap"; break;
      case EpisodeEnd::Collision: text += " \u00b7 ended by a collision"; break;
      case EpisodeEnd::Running: text += " \u00b7 did not land"; break;
    }
  }
  return text;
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
  // A battery: a body with a terminal, filled to the charge left, green turning red below 30%.
  const float w = std::round(5 * px), h = std::round(0.95f * px), nub = std::round(0.25f * px);
  const ImVec2 body_max(max.x - nub, std::round(mid + 0.5f * h)), body_min(body_max.x - w, std::round(mid - 0.5f * h));
  const float charge = static_cast<float>(std::clamp(s.battery, 0.0, 1.0));
  const Rgb fill =
      charge > 0.3f ? palette::kBatteryFull : mix(palette::kBatteryLow, palette::kBatteryFull, charge / 0.3f);
  const float inset = std::max(2.0f, std::round(0.14f * px));
  dl->AddRectFilled(ImVec2(body_min.x + inset, body_min.y + inset),
                    ImVec2(body_min.x + inset + (w - 2 * inset) * charge, body_max.y - inset), im(fill));
  add_rect(dl, body_min, body_max, im(palette::kInk), 0.15f * px, std::max(1.5f, 0.09f * px));
  dl->AddRectFilled(ImVec2(body_max.x, mid - 0.25f * h), ImVec2(body_max.x + nub, mid + 0.25f * h), im(palette::kInk));
  draw_text(dl, fonts, TextRole::Label, ImVec2(body_min.x - 0.5f * px, mid), im(palette::kInk),
            fmt::format("Battery {:.0f}%", 100 * charge), Align::End, Align::Centre);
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

SceneFigure episode_figure(const Field& field, const EpisodeRecord& episode, std::string_view planner) {
  SceneFigure f;
  f.scene = episode_scene(field, episode);
  const bool flown = !episode.actions.empty();
  f.title = title_of(field, flown ? planner : std::string_view());
  if (!flown) {
    f.subtitle = field_summary(field);
  } else {
    f.subtitle = metrics_summary(episode.metrics, episode.final_state.end, true);
    if (episode.final_state.end == EpisodeEnd::Landed) f.scene.uav.reset();
  }
  f.legend = scene_legend(f.scene);
  return f;
}

SceneFigure episode_frame(const Field& field, const EpisodeRecord& episode, std::string_view planner, int step) {
  if (episode.states.empty()) return episode_frame(field, replay(field, {}), planner, step);
  SceneFigure f;
  const int steps = episode.steps();
  step = std::clamp(step, 0, steps);
  f.scene = episode_scene(field, episode, step);
  f.title = title_of(field, planner);
  const EpisodeState& now = episode.states[step];
  f.subtitle = metrics_summary(episode.metrics_after[step], now.end, step == steps);
  // The legend of this step: the PoIs by their class now, those lost so far, the path 0 -> step.
  f.legend = scene_legend(f.scene);
  f.legend_room = scene_legend(episode_scene(field, episode));
  f.status = PlaybackStatus{step,
                            steps,
                            now.battery / field.params().CE,
                            now.visited_count,
                            field.poi_count(),
                            field.dynamic() ? std::optional<int>(now.lost_count) : std::nullopt};
  return f;
}

}  // namespace farlab::render
