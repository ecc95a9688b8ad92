// The centre of the window: the field as the renderer draws it (the same figure as
// farlab-headless render), painted on with the mouse, and the training curves below it.
#include <fmt/format.h>
#include <imgui.h>

#include <cmath>
#include <limits>

#include "app/window/lab.h"
#include "render/curves_figure.h"
#include "render/palette.h"
#include "render/scene_figure.h"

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
  }
  return "";
}

constexpr const char* kActionNames[] = {"north", "east", "south", "west", "land"};

// The window draws the curves from at most this many evenly spaced episodes: some 60 per pixel
// column of a panel, plenty for the band and the mean, and a redraw of a few milliseconds
// however long the training (farlab-headless plot draws every episode).
constexpr std::size_t kPreviewRows = 20000;

}  // namespace

void Lab::draw_field_view() {
  const ImVec2 min = ImGui::GetCursorScreenPos();
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  const ImVec2 max(min.x + avail.x, min.y + avail.y);
  ImDrawList* dl = ImGui::GetWindowDrawList();
  if (!field_) {
    dl->AddRectFilled(min, max, render::im(render::palette::kPaper));
    ImGui::SetCursorScreenPos(ImVec2(min.x + 20, min.y + 20));
    ImGui::PushStyleColor(ImGuiCol_Text, render::im(render::palette::kHighRisk));
    ImGui::TextUnformatted(("The field is not valid: " + field_problem_).c_str());
    ImGui::PopStyleColor();
    return;
  }
  const render::SceneFigure figure = current_figure();
  const render::SceneFigureLayout layout = render::layout_scene_figure(min, max, figure, fonts_);
  render::draw_scene_figure(dl, min, max, figure, fonts_);

  // The field check's findings, outlined where they are.
  const render::FieldView& view = layout.field;
  const float thick = std::max(2.0f, std::round(view.cell * 0.07f));
  for (const FieldIssue& issue : editor_.issues()) {
    for (const Cell c : issue.cells) {
      const ImVec2 a = view.corner(c);
      dl->AddRect(ImVec2(a.x + thick / 2, a.y + thick / 2),
                  ImVec2(a.x + view.cell - thick / 2, a.y + view.cell - thick / 2), IM_COL32(255, 0, 200, 255), 0, 0,
                  thick);
    }
  }

  // Painting: the whole view is one button so ImGui gives it the mouse.
  ImGui::SetCursorScreenPos(min);
  ImGui::InvisibleButton("##field", ImVec2(std::max(avail.x, 1.0f), std::max(avail.y, 1.0f)));
  const bool hovered = ImGui::IsItemHovered();
  const ImVec2 mouse = ImGui::GetIO().MousePos;
  const Cell cell{static_cast<int>(std::floor((mouse.x - view.origin.x) / view.cell)),
                  static_cast<int>(std::floor((mouse.y - view.origin.y) / view.cell))};
  const bool on_field = view.cell > 0 && field_->inside(cell);
  if (ImGui::IsItemActivated() && on_field) painting_ = may_edit();
  if (painting_ && ImGui::IsItemActive() && on_field) editor_.paint(cell, tool_);
  if (painting_ && !ImGui::IsItemActive()) {
    painting_ = false;
    editor_.end_stroke();
  }

  if (hovered && on_field) {
    const ImVec2 a = view.corner(cell);
    dl->AddRect(a, ImVec2(a.x + view.cell, a.y + view.cell), IM_COL32(0, 120, 255, 255), 0, 0, 2);
    ImGui::BeginTooltip();
    const CellContent content = content_at(editor_.scenario(), cell);
    ImGui::Text("cell (%d, %d): %s", cell.x, cell.y, content_name(content));
    const int poi = field_->poi_at(field_->index(cell));
    if (poi >= 0) {
      const Poi& p = field_->pois()[poi];
      ImGui::Text("PoI %d, %s", poi, risk_label(p.risk));
      if (std::isfinite(p.fire_distance)) {
        ImGui::Text("%.2f cells from the nearest fire", p.fire_distance);
      } else {
        ImGui::TextUnformatted("no fire on the field");
      }
    }
    if (overlay_) {
      const int i = field_->index(cell);
      if (i < static_cast<int>(overlay_->greedy.size()) && overlay_->greedy[i]) {
        ImGui::Text("greedy action: %s", kActionNames[static_cast<int>(*overlay_->greedy[i])]);
      }
      if (i < static_cast<int>(overlay_->value.size()) && std::isfinite(overlay_->value[i])) {
        ImGui::Text("value %.3f", overlay_->value[i]);
      }
    }
    ImGui::TextDisabled("left button: paint %s", std::string(to_string(tool_)).c_str());
    ImGui::EndTooltip();
  }
}

void Lab::draw_curves_view() {
  const ImVec2 min = ImGui::GetCursorScreenPos();
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  const std::string title = fmt::format("Training of {} ({}) on {}", session_.request().planner,
                                        session_.request().preset.empty() ? "default" : session_.request().preset,
                                        field_ ? field_->scenario().name : "");
  const ImVec2 max(min.x + avail.x, min.y + avail.y);
  curves_drawing_.draw(ImGui::GetWindowDrawList(), min, max, [&](ImDrawList* dl) {
    render::draw_curves_figure(dl, min, max, curves_.preview(kPreviewRows), title, fonts_);
  });
}

void Lab::draw_status_bar() {
  const bool unsaved = editor_.revision() != saved_revision_;
  ImGui::AlignTextToFramePadding();
  ImGui::TextDisabled("%s%s", scenario_path_.empty() ? "(not saved)" : scenario_path_.string().c_str(),
                      unsaved ? " *" : "");
  ImGui::SameLine();
  ImGui::TextDisabled("| tool: %s | longest frame of the last 2 s: %.0f ms", std::string(to_string(tool_)).c_str(),
                      worst_frame_seconds_ * 1000);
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
