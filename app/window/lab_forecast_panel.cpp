// The forecast overlay in the window (SPEC section 11): the player's toggle and its members,
// ticks and seed, the asks for the state on screen, and the tooltip's lines.
#include <imgui.h>

#include <algorithm>
#include <cmath>

#include "app/window/lab.h"
#include "sim/largest_forecast.h"
#include "sim/world.h"

namespace farlab::app {

namespace {

// A share as the count of members it is of: exact, where a per cent rounds 999 of 1000 to 100.
long members_of(const FireChances& chances, double share) { return std::lround(share * chances.members); }

}  // namespace

void Lab::draw_forecast_controls() {
  if (!player_.field().dynamic()) return;
  ImGui::Separator();
  command_checkbox("overlay_forecast");
  if (!forecast_overlay_) return;
  const float width = 7 * ImGui::GetFontSize();
  ImGui::SetNextItemWidth(width);
  ImGui::InputInt("members", &forecast_request_.members, 100, 1000);
  forecast_request_.members = std::clamp(forecast_request_.members, 1, kMostForecastMembers);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("How many continuations of the fire of now the shares are of");
  ImGui::SetNextItemWidth(width);
  ImGui::InputInt("ticks", &forecast_request_.ticks, 1, 10);
  forecast_request_.ticks = std::clamp(forecast_request_.ticks, 1, kMostForecastTicks);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("How far ahead, in fire ticks of %d steps each", player_.field().tick_every());
  ImGui::SetNextItemWidth(width);
  ImGui::InputScalar("forecast seed", ImGuiDataType_U64, &forecast_request_.seed, nullptr, nullptr, "%llu");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("The forecaster's own seed, never the fire's");
  if (forecast_.pending()) {
    ImGui::TextDisabled("forecasting...");
  } else if (forecast_.shown()) {
    ImGui::TextDisabled("made in %.1f ms", forecast_.seconds() * 1000);
  }
}

void Lab::refresh_forecast() {
  forecast_.update();
  if (!forecast_overlay_) return;
  // The state the field view shows: the player's step, else the Dynamics panel's preview, else the start.
  if (!player_.empty()) {
    if (player_.field().dynamic()) forecast_.request(player_.field_ptr(), player_.state(), forecast_request_);
    return;
  }
  const std::shared_ptr<const Field>& field = document_.field();
  if (!field || !field->dynamic()) return;
  forecast_.request(field, !preview_.empty() && preview_.tick() > 0 ? preview_.state() : start_episode(*field),
                    forecast_request_);
}

void Lab::forecast_tooltip(int cell) const {
  const FireChances* chances = forecast_overlay_ ? forecast_.shown() : nullptr;
  if (!chances) return;
  if (cell < static_cast<int>(chances->burning.size()))
    ImGui::Text("forecast: on fire within %d ticks in %ld of %d members", chances->ticks,
                members_of(*chances, chances->burning[cell]), chances->members);
  const Field& field = forecast_.shown_field();
  const EpisodeState& state = forecast_.shown_state();
  for (int p = 0; p < static_cast<int>(chances->lost.size()); ++p)
    if (std::isfinite(chances->lost[p]) && poi_cell(field, state, p) == cell)
      ImGui::Text("PoI %d: lost by then in %ld of %d members", p, members_of(*chances, chances->lost[p]),
                  chances->members);
}

}  // namespace farlab::app
