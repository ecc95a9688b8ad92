// The left-hand panels: painting tools, new and random fields, the field check, and the
// environment's parameters (SPEC section 2).
#include <fmt/format.h>
#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <string>

#include "app/window/lab.h"
#include "sim/presets.h"

namespace farlab::app {

namespace {

void help_marker(const char* text) {
  ImGui::SameLine();
  ImGui::TextDisabled("(?)");
  if (ImGui::IsItemHovered()) {
    ImGui::BeginTooltip();
    ImGui::PushTextWrapPos(ImGui::GetFontSize() * 28);
    ImGui::TextUnformatted(text);
    ImGui::PopTextWrapPos();
    ImGui::EndTooltip();
  }
}

}  // namespace

void Lab::draw_edit_panel() {
  ImGui::PushTextWrapPos(0);
  ImGui::TextDisabled("Click or drag on the field to paint");
  ImGui::PopTextWrapPos();
  for (std::size_t i = 0; i < std::size(kTools); ++i) {
    if (i > 0 && i != 3) ImGui::SameLine();
    const std::string id = "tool_" + std::string(to_string(kTools[i]));
    const Command& c = commands_.get(id);
    command_button(id, ImVec2(0, 0), fmt::format("{} ({})", c.label, c.keys()).c_str());
  }
  ImGui::Separator();

  FieldEditor& editor = document_.editor();
  const Scenario& s = editor.scenario();
  const std::shared_ptr<const Field>& field = document_.field();
  // ImGui edits its own copy while the field is active; the name changes on Enter.
  std::string name = s.name;
  ImGui::SetNextItemWidth(-1);
  if (ImGui::InputText("##name", &name, ImGuiInputTextFlags_EnterReturnsTrue) && name != s.name && may_edit()) {
    editor.set_name(name);
  }
  ImGui::Text("%d x %d cells, base (%d, %d)", s.width, s.height, s.base.x, s.base.y);
  int fleet = s.fleet;
  ImGui::SetNextItemWidth(8 * ImGui::GetFontSize());
  // Steps of one, each an undo step of its own (a slider dragged would make one per frame).
  if (ImGui::InputInt("fleet size", &fleet, 1, 1) && fleet != s.fleet && may_edit()) editor.set_fleet(fleet);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("UAVs flying from the base together (SPEC section 10); saved with the scenario");
  if (field) {
    ImGui::Text("%zu fires, %zu obstacles, %d PoIs", s.fires.size(), s.obstacles.size(), field->poi_count());
    ImGui::Text("HR %d   MR %d   LR %d", field->count(Risk::High), field->count(Risk::Moderate),
                field->count(Risk::Low));
  }

  if (ImGui::CollapsingHeader("New field", ImGuiTreeNodeFlags_DefaultOpen)) {
    ImGui::SetNextItemWidth(8 * ImGui::GetFontSize());
    ImGui::InputInt("width", &new_width_);
    ImGui::SetNextItemWidth(8 * ImGui::GetFontSize());
    ImGui::InputInt("height", &new_height_);
    new_width_ = std::clamp(new_width_, kMinFieldSide, kMaxFieldSide);
    new_height_ = std::clamp(new_height_, kMinFieldSide, kMaxFieldSide);
    if (ImGui::Button("Empty field")) new_field(new_width_, new_height_);
    ImGui::Spacing();
    const std::span<const Preset> all = presets();
    const Preset& preset = all[random_preset_];
    ImGui::SetNextItemWidth(8 * ImGui::GetFontSize());
    if (ImGui::BeginCombo("preset", std::string(preset.name).c_str())) {
      for (std::size_t i = 0; i < all.size(); ++i) {
        if (ImGui::Selectable(std::string(all[i].name).c_str(), static_cast<int>(i) == random_preset_)) {
          random_preset_ = static_cast<int>(i);
          random_configuration_ = 0;
        }
      }
      ImGui::EndCombo();
    }
    const auto configuration_label = [](const Configuration& c) {
      return fmt::format("{} PoIs, {} fires, {} obstacles", c.pois, c.fires, c.obstacles);
    };
    ImGui::SetNextItemWidth(-1);
    if (ImGui::BeginCombo("##configuration",
                          configuration_label(all[random_preset_].configurations[random_configuration_]).c_str())) {
      const std::span<const Configuration> configurations = all[random_preset_].configurations;
      for (std::size_t i = 0; i < configurations.size(); ++i) {
        if (ImGui::Selectable(configuration_label(configurations[i]).c_str(),
                              static_cast<int>(i) == random_configuration_)) {
          random_configuration_ = static_cast<int>(i);
        }
      }
      ImGui::EndCombo();
    }
    ImGui::SetNextItemWidth(8 * ImGui::GetFontSize());
    ImGui::InputInt("seed##field", &random_seed_);
    random_seed_ = std::max(random_seed_, 0);
    if (ImGui::Button("Random field")) random_field(random_preset_, random_configuration_, random_seed_);
    help_marker("Draws the preset's configuration as farlab-headless generate --preset P --pois N --seed S does.");
  }

  if (ImGui::CollapsingHeader("Shape", ImGuiTreeNodeFlags_DefaultOpen)) {
    ImGui::PushTextWrapPos(0);
    ImGui::TextDisabled("Cells outside the shape become no-fly (outside the area); paint more with the no-fly tool.");
    ImGui::PopTextWrapPos();
    for (std::size_t i = 0; i < std::size(kStencils); ++i) {
      if (i > 0) ImGui::SameLine();
      command_button("shape_" + std::string(to_string(kStencils[i])));
    }
    ImGui::SameLine();
    command_button("clear_no_fly", ImVec2(0, 0), "none");
    if (!s.no_fly.empty())
      ImGui::Text("%zu no-fly cells, %zu to fly", s.no_fly.size(),
                  static_cast<std::size_t>(s.width * s.height) - s.no_fly.size());
  }

  if (ImGui::CollapsingHeader("Field check", ImGuiTreeNodeFlags_DefaultOpen)) {
    ImGui::PushTextWrapPos(0);
    if (!document_.problem().empty()) {
      ImGui::TextColored(ImVec4(0.95f, 0.35f, 0.3f, 1), "%s", document_.problem().c_str());
    } else if (editor.issues().empty()) {
      ImGui::TextColored(ImVec4(0.4f, 0.85f, 0.45f, 1), "Every PoI can be reached and brought home.");
    } else {
      for (const FieldIssue& issue : editor.issues()) {
        ImGui::TextColored(ImVec4(0.95f, 0.6f, 0.25f, 1), "%s", issue.message.c_str());
      }
      ImGui::TextDisabled("Their cells are outlined in magenta in the field.");
    }
    ImGui::PopTextWrapPos();
  }
}

void Lab::draw_parameters_panel() {
  Params p = document_.scenario().params;
  bool changed = false;
  const auto real = [&](const char* label, double& value, double step, const char* help) {
    ImGui::SetNextItemWidth(9 * ImGui::GetFontSize());
    if (ImGui::InputDouble(label, &value, step, step * 10, "%.4g", ImGuiInputTextFlags_EnterReturnsTrue)) {
      changed = true;
    }
    help_marker(help);
  };
  ImGui::TextDisabled("Risk classes (Eq. 3)");
  real("d_high", p.d_high, 0.5, "HR: distance to the nearest fire at most this");
  real("d_mod", p.d_mod, 0.5, "MR: distance above d_high and at most this; LR beyond");
  ImGui::TextDisabled("Energy (Eqs. 6, 7)");
  real("CE", p.CE, 0.5, "Initial battery");
  real("E_base", p.E_base, 0.005, "Energy of one flight step");
  real("alpha", p.alpha, 0.001, "Extra energy of a PoI visit");
  real("beta", p.beta, 0.005, "Extra energy of a collision");
  ImGui::TextDisabled("Rewards (Eqs. 12, 13)");
  real("G", p.G, 0.5, "Collision penalty constant");
  ImGui::SetNextItemWidth(9 * ImGui::GetFontSize());
  if (ImGui::InputInt("nlr_floor", &p.nlr_floor, 1, 1, ImGuiInputTextFlags_EnterReturnsTrue)) changed = true;
  help_marker("N_LR in Eq. 13 is raised to at least this");
  if (ImGui::Checkbox("terminate_on_collision", &p.terminate_on_collision)) changed = true;
  bool capped = p.max_steps.has_value();
  if (ImGui::Checkbox("step cap", &capped)) {
    p.max_steps = capped ? std::optional<int>(100) : std::nullopt;
    changed = true;
  }
  if (p.max_steps) {
    ImGui::SameLine();
    ImGui::SetNextItemWidth(6 * ImGui::GetFontSize());
    int steps = *p.max_steps;
    if (ImGui::InputInt("##max_steps", &steps, 1, 10, ImGuiInputTextFlags_EnterReturnsTrue)) {
      p.max_steps = std::max(1, steps);
      changed = true;
    }
  }
  if (changed) {
    if (const std::optional<ParamProblem> problem = find_param_problem(p)) {
      message(fmt::format("{} {}", problem->field, problem->message), true);
    } else if (may_edit()) {
      document_.editor().set_params(p);
    }
  }
  ImGui::Spacing();
  if (ImGui::Button("Defaults")) {
    if (may_edit()) document_.editor().set_params(Params{});
  }
}

}  // namespace farlab::app
