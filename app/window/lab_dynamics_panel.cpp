// The left-hand Dynamics tab: spreading fire (SPEC section 7) edited as the rest of the
// scenario is, and a preview that scrubs the fire through time without a flight.
#include <fmt/format.h>
#include <imgui.h>

#include <array>
#include <cstdint>
#include <optional>

#include "app/window/lab.h"

namespace farlab::app {

namespace {

// The wind picker's buttons as a compass: N up (y - 1), the centre left empty.
constexpr std::array<std::optional<Wind>, 9> kCompass = {Wind::NW, Wind::N,  Wind::NE, Wind::W, std::nullopt,
                                                         Wind::E,  Wind::SW, Wind::S,  Wind::SE};

}  // namespace

void Lab::draw_dynamics_panel() {
  FieldEditor& editor = document_.editor();
  const std::optional<Dynamics>& current = editor.scenario().dynamics;
  bool enabled = current.has_value();
  Dynamics d = current.value_or(Dynamics{});
  bool edited = false;  // a value changed this frame
  bool let_go = false;  // a widget was let go: the edit so far is one undo step
  const auto track = [&](bool changed) {
    edited |= changed;
    let_go |= ImGui::IsItemDeactivated();
  };
  const float width = 9 * ImGui::GetFontSize();

  track(ImGui::Checkbox("spreading fire", &enabled));
  if (!enabled) {
    ImGui::PushTextWrapPos(0);
    ImGui::TextDisabled(
        "A static field: the fire stays as painted. Spreading fire ticks after every few steps, "
        "igniting neighbours with a chance that the wind raises downwind.");
    ImGui::PopTextWrapPos();
  } else {
    ImGui::SetNextItemWidth(width);
    track(ImGui::SliderInt("every", &d.every, 1, 50, "%d steps", ImGuiSliderFlags_AlwaysClamp));
    ImGui::SetNextItemWidth(width);
    const double zero = 0, one = 1, calm = 0, gale = 20;
    track(ImGui::SliderScalar("p_burn", ImGuiDataType_Double, &d.p_burn, &zero, &one, "%.2f",
                              ImGuiSliderFlags_AlwaysClamp));
    ImGui::TextDisabled("wind blows to");
    ImGui::PushStyleVar(ImGuiStyleVar_ItemSpacing, ImVec2(2, 2));
    const ImVec2 button(2.4f * ImGui::GetFontSize(), 0);
    for (std::size_t i = 0; i < kCompass.size(); ++i) {
      if (i % 3 != 0) ImGui::SameLine();
      if (!kCompass[i]) {
        ImGui::Dummy(button);
        continue;
      }
      const Wind w = *kCompass[i];
      const bool on = d.wind_to == w;
      if (on) ImGui::PushStyleColor(ImGuiCol_Button, ImGui::GetStyleColorVec4(ImGuiCol_ButtonActive));
      if (ImGui::Button(std::string(wind_name(w)).c_str(), button)) {
        d.wind_to = w;
        edited = let_go = true;
      }
      if (on) ImGui::PopStyleColor();
    }
    ImGui::PopStyleVar();
    ImGui::SetNextItemWidth(width);
    track(ImGui::SliderScalar("wind speed", ImGuiDataType_Double, &d.wind_speed, &calm, &gale, "%.1f m/s",
                              ImGuiSliderFlags_AlwaysClamp));
    ImGui::SetNextItemWidth(width);
    track(ImGui::InputScalar("fire seed", ImGuiDataType_U64, &d.seed, nullptr, nullptr, "%llu",
                             ImGuiInputTextFlags_EnterReturnsTrue));
    track(ImGui::Checkbox("PoIs flee", &d.flee));
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("After each tick a waiting PoI steps away from the fire");
  }

  if (edited && may_edit()) {
    editor.set_dynamics(enabled ? std::optional<Dynamics>(d) : std::nullopt);
    sync();
  }
  if (let_go) editor.end_stroke();

  ImGui::Separator();
  command_checkbox("overlay_arrival");
  if (!enabled) return;
  ImGui::TextDisabled("Preview, without a flight");
  if (!player_.empty()) {
    ImGui::PushTextWrapPos(0);
    ImGui::TextDisabled("The field shows the flight in the player, with the fire of the step shown.");
    ImGui::PopTextWrapPos();
    return;
  }
  if (preview_.empty()) return;
  int tick = preview_.tick();
  ImGui::SetNextItemWidth(-1);
  if (ImGui::SliderInt("##preview", &tick, 0, preview_.last_tick(), "tick %d")) preview_.seek(tick);
  const EpisodeState& s = preview_.state();
  ImGui::Text("after step %d: %d of %d PoIs lost", preview_.step(), s.lost_count, document_.field()->poi_count());
}

}  // namespace farlab::app
