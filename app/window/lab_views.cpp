// The centre of the window: the field as the renderer draws it (the same figure as
// farlab-headless render), painted on with the mouse, and below a splitter the training curves.
#include <fmt/format.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "app/window/lab.h"
#include "render/curves_figure.h"
#include "render/legend.h"
#include "render/palette.h"
#include "render/portable_shapes.h"
#include "render/scene_figure.h"
#include "sim/action_words.h"

namespace farlab::app {

namespace {

const char* risk_label(Risk risk) {
  switch (risk) {
    case Risk::High: return "high risk (HR)";
    case Risk::Moderate: return "moderate risk (MR)";
    case Risk::Low: return "low risk (LR)";
  }
  return "";
}

const char* content_name(CellContent content) {
  switch (content) {
    case CellContent::Free: return "free";
    case CellContent::Fire: return "fire";
    case CellContent::Obstacle: return "obstacle";
    case CellContent::Poi: return "PoI";
    case CellContent::Base: return "base station";
    case CellContent::NoFly: return "no-fly (outside the area)";
  }
  return "";
}

// The window draws the curves from at most this many evenly spaced episodes: some 60 per pixel
// column of a panel, plenty for the band and the mean, and a redraw of a few milliseconds
// however long the training (farlab-headless plot draws every episode).
constexpr std::size_t kPreviewRows = 20000;

// The splitter between the field and the curves: its height, and the least share of the centre
// either side keeps.
constexpr float kSplitter = 6;
constexpr float kMinShare = 0.15f;

// The field figure laid out in [min, max] with its legend in a column at the right instead of
// below when that gives the field bigger cells (a pane wider than tall), the field and its legend
// centred together: the figure's rectangle, and the legend's corner when it moved.
struct FieldViewLayout {
  ImVec2 figure_min, figure_max;
  std::optional<ImVec2> side_legend;
  float legend_width = 0;
};

FieldViewLayout layout_field_view(ImVec2 min, ImVec2 max, const render::SceneFigure& figure,
                                  const render::Fonts& fonts) {
  const FieldViewLayout below{min, max, std::nullopt, 0};
  if (figure.legend.empty()) return below;
  const float gap = std::round(fonts.px(render::TextRole::Label));
  const ImVec2 column = render::legend_size(figure.legend, 14 * fonts.px(render::TextRole::Label), fonts);
  const ImVec2 figure_max(max.x - column.x - gap, max.y);
  if (figure_max.x <= min.x) return below;
  render::SceneFigure bare = figure;
  bare.legend.clear();
  const render::FieldView side = render::layout_scene_figure(min, figure_max, bare, fonts).field;
  if (side.cell <= render::layout_scene_figure(min, max, figure, fonts).field.cell) return below;
  const float field_width = side.max().x - side.origin.x;
  const float shift =
      std::max(0.0f, std::round(min.x + 0.5f * (max.x - min.x - field_width - gap - column.x) - side.origin.x));
  return {ImVec2(min.x + shift, min.y), ImVec2(figure_max.x + shift, max.y),
          ImVec2(side.max().x + shift + gap, side.origin.y), column.x};
}

}  // namespace

void Lab::draw_centre(ImVec2 min, ImVec2 size) {
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                                 ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoTitleBar |
                                 ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse;
  ImGui::SetNextWindowPos(min);
  ImGui::SetNextWindowSize(size);
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
  ImGui::PushStyleVar(ImGuiStyleVar_ItemSpacing, ImVec2(0, 0));
  ImGui::Begin("##centre", nullptr, flags);
  // A planner that does not learn by episodes (the oracle: one record) has no curves to show.
  const bool curves = show_curves_ && training_.curves().rows() > 1;
  const float curves_height = curves ? std::round(size.y * curves_share_) : 0;
  const float field_height = size.y - curves_height - (curves ? kSplitter : 0);
  ImGui::BeginChild("##field_view", ImVec2(size.x, field_height), false, flags);
  draw_field_view();
  ImGui::EndChild();
  if (curves) {
    const ImVec2 bar = ImGui::GetCursorScreenPos();
    ImGui::InvisibleButton("##splitter", ImVec2(size.x, kSplitter));
    const bool active = ImGui::IsItemActive();
    if (ImGui::IsItemHovered() || active) ImGui::SetMouseCursor(ImGuiMouseCursor_ResizeNS);
    if (active)
      curves_share_ = std::clamp(curves_share_ - ImGui::GetIO().MouseDelta.y / size.y, kMinShare, 1 - kMinShare);
    ImGui::GetWindowDrawList()->AddRectFilled(
        bar, ImVec2(bar.x + size.x, bar.y + kSplitter),
        ImGui::GetColorU32(active ? ImGuiCol_SeparatorActive : ImGuiCol_Separator));
    ImGui::BeginChild("##curves_view", ImVec2(size.x, curves_height), false, flags);
    draw_curves_view();
    ImGui::EndChild();
  }
  ImGui::End();
  ImGui::PopStyleVar(2);
}

void Lab::draw_field_view() {
  // Zoomed in, the figure is larger than the pane, which shows the part at the zoom's scroll.
  const ImVec2 pane = ImGui::GetCursorScreenPos();
  const ImVec2 pane_size = ImGui::GetContentRegionAvail();
  zoom_.set_pane({pane_size.x, pane_size.y});
  const ImVec2 min(pane.x - zoom_.scroll().x, pane.y - zoom_.scroll().y);
  const ImVec2 avail(pane_size.x * zoom_.zoom(), pane_size.y * zoom_.zoom());
  const ImVec2 max(min.x + avail.x, min.y + avail.y);
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->AddRectFilled(pane, ImVec2(pane.x + pane_size.x, pane.y + pane_size.y), render::im(render::palette::kPaper));
  const std::shared_ptr<const Field>& field = document_.field();
  if (!field) {
    ImGui::SetCursorScreenPos(ImVec2(pane.x + 20, pane.y + 20));
    ImGui::PushStyleColor(ImGuiCol_Text, render::im(render::palette::kHighRisk));
    ImGui::TextUnformatted(("The field is not valid: " + document_.problem()).c_str());
    ImGui::PopStyleColor();
    return;
  }
  render::SceneFigure figure = current_figure();
  const FieldViewLayout room = layout_field_view(min, max, figure, fonts_);
  if (room.side_legend) {
    render::draw_legend(dl, *room.side_legend, room.legend_width, figure.legend, fonts_);
    figure.legend.clear();
  }
  const render::SceneFigureLayout layout =
      render::layout_scene_figure(room.figure_min, room.figure_max, figure, fonts_);
  render::draw_scene_figure(dl, room.figure_min, room.figure_max, figure, fonts_, false);

  // The field check's findings, outlined where they are.
  const render::FieldView& view = layout.field;
  const float thick = std::max(2.0f, std::round(view.cell * 0.07f));
  for (const FieldIssue& issue : document_.editor().issues()) {
    for (const Cell c : issue.cells) {
      const ImVec2 a = view.corner(c);
      render::add_rect(dl, ImVec2(a.x + thick / 2, a.y + thick / 2),
                       ImVec2(a.x + view.cell - thick / 2, a.y + view.cell - thick / 2), IM_COL32(255, 0, 200, 255), 0,
                       thick);
    }
  }

  if (zoom_.zoom() > 1) {
    const std::string note =
        fmt::format("zoom {:.1f}x: Ctrl+wheel zooms, the wheel or a right drag scrolls, Ctrl+0 fits", zoom_.zoom());
    const ImVec2 at(pane.x + 6, pane.y + pane_size.y - ImGui::GetFontSize() - 6);
    const ImVec2 extent = ImGui::CalcTextSize(note.c_str());
    dl->AddRectFilled(ImVec2(at.x - 3, at.y - 2), ImVec2(at.x + extent.x + 3, at.y + extent.y + 2),
                      IM_COL32(255, 255, 255, 220));
    dl->AddText(at, IM_COL32(60, 60, 60, 255), note.c_str());
  }

  // Painting: the whole view is one button so ImGui gives it the mouse.
  ImGui::SetCursorScreenPos(pane);
  ImGui::InvisibleButton("##field", ImVec2(std::max(pane_size.x, 1.0f), std::max(pane_size.y, 1.0f)));
  const bool hovered = ImGui::IsItemHovered();
  const ImVec2 mouse = ImGui::GetIO().MousePos;
  const ImGuiIO& io = ImGui::GetIO();
  // Ctrl+wheel zooms about the mouse; the wheel scrolls (Shift+wheel sideways), as does a drag
  // with the right button.
  if (hovered && io.MouseWheel != 0) {
    const float step = 3 * ImGui::GetFontSize() * io.MouseWheel;
    if (io.KeyCtrl) {
      zoom_.zoom_by(std::pow(1.25f, io.MouseWheel), {mouse.x - pane.x, mouse.y - pane.y});
    } else if (io.KeyShift) {
      zoom_.pan(step, 0);
    } else {
      zoom_.pan(0, step);
    }
  }
  if (hovered && ImGui::IsMouseDragging(ImGuiMouseButton_Right)) zoom_.pan(io.MouseDelta.x, io.MouseDelta.y);
  const Cell cell{static_cast<int>(std::floor((mouse.x - view.origin.x) / view.cell)),
                  static_cast<int>(std::floor((mouse.y - view.origin.y) / view.cell))};
  const bool on_field = view.cell > 0 && field->inside(cell);
  if (ImGui::IsItemActivated() && on_field) painting_ = may_edit();
  if (painting_ && ImGui::IsItemActive() && on_field) document_.editor().paint(cell, tool_);
  if (painting_ && !ImGui::IsItemActive()) {
    painting_ = false;
    document_.editor().end_stroke();
  }

  if (hovered && on_field) {
    const ImVec2 a = view.corner(cell);
    render::add_rect(dl, a, ImVec2(a.x + view.cell, a.y + view.cell), IM_COL32(0, 120, 255, 255), 0, 2);
    ImGui::BeginTooltip();
    const CellContent content = content_at(document_.scenario(), cell);
    ImGui::Text("cell (%d, %d): %s", cell.x, cell.y, content_name(content));
    const int poi = field->poi_at(field->index(cell));
    if (poi >= 0) {
      const Poi& p = field->pois()[poi];
      ImGui::Text("PoI %d, %s", poi, risk_label(p.risk));
      if (std::isfinite(p.fire_distance)) {
        ImGui::Text("%.2f cells from the nearest fire", p.fire_distance);
      } else {
        ImGui::TextUnformatted("no fire on the field");
      }
    }
    if (figure.scene.overlay) {
      // The inspection as drawn holds both: the tooltip shows both.
      const CellOverlay& inspection = *overlay_.inspection();
      const int i = field->index(cell);
      if (i < static_cast<int>(inspection.greedy.size()) && inspection.greedy[i]) {
        ImGui::Text("greedy action: %s", action_word(*inspection.greedy[i]));
      }
      if (i < static_cast<int>(inspection.value.size()) && std::isfinite(inspection.value[i])) {
        ImGui::Text("value %.3f", inspection.value[i]);
      }
    }
    forecast_tooltip(field->index(cell));
    ImGui::TextDisabled("left button: paint %s", std::string(to_string(tool_)).c_str());
    ImGui::EndTooltip();
  }
}

void Lab::draw_curves_view() {
  const ImVec2 min = ImGui::GetCursorScreenPos();
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  const TrainingRequest& request = training_.request();
  const std::string title = fmt::format("Training of {} ({}) on {}", request.planner,
                                        request.preset.empty() ? "default" : request.preset, document_.scenario().name);
  const ImVec2 max(min.x + avail.x, min.y + avail.y);
  curves_drawing_.draw(ImGui::GetWindowDrawList(), min, max, [&](ImDrawList* dl) {
    render::draw_curves_figure(dl, min, max, training_.curves().preview(kPreviewRows), title, fonts_);
  });
}

void Lab::draw_status_bar() {
  ImGui::AlignTextToFramePadding();
  ImGui::TextDisabled("%s%s", document_.path().empty() ? "(not saved)" : document_.path().string().c_str(),
                      document_.dirty() ? " *" : "");
  ImGui::SameLine();
  ImGui::TextDisabled("| tool: %s | longest frame of the last 2 s: %.0f ms", std::string(to_string(tool_)).c_str(),
                      frame_times_.worst_recent() * 1000);
  if (video_) {
    ImGui::SameLine();
    ImGui::ProgressBar(static_cast<float>(video_->progress()), ImVec2(12 * ImGui::GetFontSize(), 0), "video");
    ImGui::SameLine();
    if (ImGui::SmallButton("Cancel video")) {
      video_->cancel();
      video_.reset();
    }
  }
  const double age = std::chrono::duration<double>(std::chrono::steady_clock::now() - message_time_).count();
  if (!message_.empty() && (message_error_ || age < 12)) {
    ImGui::SameLine();
    ImGui::TextColored(message_error_ ? ImVec4(1, 0.45f, 0.4f, 1) : ImVec4(0.75f, 0.9f, 0.75f, 1), "| %s",
                       message_.c_str());
  }
}

}  // namespace farlab::app
