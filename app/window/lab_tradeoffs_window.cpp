// The Trade-offs window (SPEC section 12): the field's exact front of (CR, EC, hr_first), every
// Compare run's flight placed on it, and a click on a front point plays that point's flight.
#include <fmt/format.h>
#include <imgui.h>

#include <span>
#include <string>

#include "app/window/lab.h"
#include "planners/front/flight_placement.h"
#include "render/front_figure.h"
#include "sim/trajectory.h"

namespace farlab::app {

namespace {

render::ObjectiveValues values_of(const ObjectivePoint& p) { return {p.coverage, p.energy, p.hr_first()}; }

std::string objectives_text(const ObjectivePoint& p) {
  const std::optional<double> hr = p.hr_first();
  return fmt::format("CR {:.3f}, EC {:.3f}, hr_first {}, {} steps", p.coverage, p.energy,
                     hr ? fmt::format("{:.2f}", *hr) : std::string("none (no HR PoI visited)"), p.steps);
}

// The front and each run's flight, labelled by its planner and its share of the front's hypervolume.
render::FrontPoints tradeoff_points(const FieldFront& f, std::span<const RunResult> runs) {
  render::FrontPoints points;
  points.hr_objective = f.space.hr_objective;
  for (const FrontPoint& p : f.front.points) points.front.push_back(values_of(p.point));
  for (const RunResult& r : runs) {
    const auto* lone = std::get_if<EpisodeRecord>(&r.episode);
    if (!lone) continue;  // the front is the lone UAV's (SPEC section 12); a fleet's flight has no place on it
    const FlightPlacement placed = place_flight(f.front, f.space, f.volume, objective_point(*lone));
    std::string label = fmt::format("{} ({})", r.planner, r.preset);
    if (placed.hypervolume_ratio) label += fmt::format(" {:.3f}", *placed.hypervolume_ratio);
    if (placed.standing == FrontStanding::NotLanded) label += " (no landing)";
    points.flights.push_back({values_of(placed.point), std::move(label), placed.standing == FrontStanding::OnFront});
  }
  return points;
}

}  // namespace

void Lab::refresh_front() {
  front_.update();
  if (show_tradeoffs_ && document_.field()) front_.request(document_.field());
}

void Lab::draw_tradeoffs_window() {
  if (!show_tradeoffs_) return;
  const float em = ImGui::GetFontSize();
  ImGui::SetNextWindowSize(ImVec2(std::round(52 * em), std::round(26 * em)), ImGuiCond_FirstUseEver);
  if (!ImGui::Begin("Trade-offs", &show_tradeoffs_)) {
    ImGui::End();
    return;
  }
  const std::shared_ptr<const Field>& field = document_.field();
  const FrontAnswer* shown = front_.shown();
  // After an edit the front of the field before stays on screen until the new one is made; its
  // flights belong to that field, so they are not played on this one.
  const bool current = shown && field && front_.shown_field() == field;
  if (!field) {
    ImGui::TextDisabled("The field is not valid.");
  } else if (front_.pending()) {
    ImGui::TextDisabled("computing the exact front...");
  } else if (shown && !shown->front) {
    ImGui::TextWrapped("No exact front: %s.", shown->refusal.c_str());
  } else if (shown) {
    ImGui::TextDisabled("%zu points on the front, hypervolume %.4f, made in %.0f ms; click a point to play its flight",
                        shown->front->front.points.size(), shown->front->volume, front_.seconds() * 1000);
  }
  if (!shown || !shown->front) {
    ImGui::End();
    return;
  }
  const render::FrontPoints points =
      tradeoff_points(*shown->front, current ? training_.comparison().results() : std::span<const RunResult>());
  const ImVec2 min = ImGui::GetCursorScreenPos();
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  if (avail.x < 4 * em || avail.y < 4 * em) {
    ImGui::End();
    return;
  }
  const ImVec2 max(min.x + avail.x, min.y + avail.y);
  ImGui::InvisibleButton("##front", avail);
  const bool clicked = ImGui::IsItemClicked();
  const bool hovered = ImGui::IsItemHovered();
  render::draw_front_figure(ImGui::GetWindowDrawList(), min, max, points, fonts_);
  if (hovered && current) {
    const render::FrontLayout layout = render::layout_front_figure(min, max, points, fonts_);
    const int k = render::front_point_at(layout, points, ImGui::GetIO().MousePos, 0.8f * em);
    if (k >= 0) {
      const FrontPoint& p = shown->front->front.points[static_cast<std::size_t>(k)];
      ImGui::SetTooltip("front point %d: %s\nclick to play its flight", k, objectives_text(p.point).c_str());
      if (clicked) show_flight(drive_player(), field, replay(*field, p.actions), fmt::format("front point {}", k));
    }
  }
  ImGui::End();
}

}  // namespace farlab::app
