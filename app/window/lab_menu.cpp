// The menu bar, the keyboard shortcuts and the lab's modal questions.
#include <GLFW/glfw3.h>
#include <fmt/format.h>
#include <imgui.h>

#include <filesystem>

#include "app/window/lab.h"

namespace farlab::app {

namespace {

std::filesystem::path asset_dir() { return std::filesystem::path(FARLAB_ASSET_DIR) / "scenarios"; }

// Letters by their GLFW key codes: the ImGui 1.86 GLFW backend indexes io.KeysDown by them.
bool pressed(int glfw_key) { return ImGui::IsKeyPressed(glfw_key, false); }
bool pressed_repeat(int glfw_key) { return ImGui::IsKeyPressed(glfw_key, true); }

}  // namespace

void Lab::handle_shortcuts() {
  const ImGuiIO& io = ImGui::GetIO();
  if (io.WantTextInput || dialog_.is_open()) return;
  const bool ctrl = io.KeyCtrl;
  if (ctrl) {
    if (pressed(GLFW_KEY_Z)) io.KeyShift ? redo() : undo();
    if (pressed(GLFW_KEY_Y)) redo();
    if (pressed(GLFW_KEY_Q)) glfwSetWindowShouldClose(glfwGetCurrentContext(), GLFW_TRUE);
    if (pressed(GLFW_KEY_S)) {
      if (scenario_path_.empty() || io.KeyShift) {
        dialog_purpose_ = DialogPurpose::SaveScenario;
        dialog_.open(FileDialog::Mode::Save, "Save scenario", settings_.last_directory,
                     editor_.scenario().name + ".json", {".json"});
      } else {
        save_scenario(scenario_path_);
      }
    }
    if (pressed(GLFW_KEY_O)) {
      dialog_purpose_ = DialogPurpose::OpenScenario;
      dialog_.open(FileDialog::Mode::Open, "Open scenario or trajectory", settings_.last_directory, "", {".json"});
    }
    return;
  }
  if (!player_.empty()) {
    if (pressed(GLFW_KEY_SPACE)) drive_player().toggle_play();
    if (pressed_repeat(GLFW_KEY_RIGHT)) drive_player().step_forward();
    if (pressed_repeat(GLFW_KEY_LEFT)) drive_player().step_back();
    if (pressed(GLFW_KEY_HOME)) drive_player().to_start();
    if (pressed(GLFW_KEY_END)) drive_player().to_end();
  }
  if (pressed(GLFW_KEY_F)) tool_ = Tool::Fire;
  if (pressed(GLFW_KEY_O)) tool_ = Tool::Obstacle;
  if (pressed(GLFW_KEY_P)) tool_ = Tool::Poi;
  if (pressed(GLFW_KEY_B)) tool_ = Tool::Base;
  if (pressed(GLFW_KEY_E)) tool_ = Tool::Erase;
  if (pressed(GLFW_KEY_T)) {
    const TrainingState state = session_.state();
    if (state != TrainingState::Training && state != TrainingState::Paused) start_training();
  }
  if (pressed(GLFW_KEY_F1)) show_shortcuts_ = true;
}

void Lab::draw_menu_bar() {
  if (!ImGui::BeginMainMenuBar()) return;
  if (ImGui::BeginMenu("File")) {
    if (ImGui::MenuItem("New field...")) show_new_field_ = true;
    if (ImGui::MenuItem("Open...", "Ctrl+O")) {
      dialog_purpose_ = DialogPurpose::OpenScenario;
      dialog_.open(FileDialog::Mode::Open, "Open scenario or trajectory", settings_.last_directory, "", {".json"});
    }
    if (ImGui::BeginMenu("Open preset")) {
      std::string error;
      const std::vector<std::string> json = {".json"};
      for (const DirectoryEntry& e : list_directory(asset_dir(), json, &error)) {
        if (!e.directory && ImGui::MenuItem(e.name.c_str())) open_file(asset_dir() / e.name, OpenAs::Template);
      }
      if (!error.empty()) ImGui::TextDisabled("%s", error.c_str());
      ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("Open recent", !settings_.recent_files.empty())) {
      const std::vector<std::string> recent = settings_.recent_files;
      for (const std::string& path : recent) {
        if (ImGui::MenuItem(path.c_str())) open_file(path);
      }
      ImGui::EndMenu();
    }
    ImGui::Separator();
    if (ImGui::MenuItem("Save", "Ctrl+S")) {
      if (scenario_path_.empty()) {
        dialog_purpose_ = DialogPurpose::SaveScenario;
        dialog_.open(FileDialog::Mode::Save, "Save scenario", settings_.last_directory,
                     editor_.scenario().name + ".json", {".json"});
      } else {
        save_scenario(scenario_path_);
      }
    }
    if (ImGui::MenuItem("Save as...", "Ctrl+Shift+S")) {
      dialog_purpose_ = DialogPurpose::SaveScenario;
      dialog_.open(FileDialog::Mode::Save, "Save scenario", settings_.last_directory, editor_.scenario().name + ".json",
                   {".json"});
    }
    if (ImGui::MenuItem("Save trajectory...", nullptr, false, !player_.empty())) {
      dialog_purpose_ = DialogPurpose::SaveTrajectory;
      dialog_.open(FileDialog::Mode::Save, "Save trajectory", settings_.last_directory,
                   editor_.scenario().name + "-trajectory.json", {".json"});
    }
    if (ImGui::MenuItem("Save trained planner...", nullptr, false, planner_to_save())) {
      dialog_purpose_ = DialogPurpose::SavePlanner;
      dialog_.open(FileDialog::Mode::Save, "Save trained planner", settings_.last_directory,
                   editor_.scenario().name + "-" + session_.request().planner + ".json", {".json"});
    }
    ImGui::Separator();
    if (ImGui::MenuItem("Export picture (PNG)...", nullptr, false, field_ != nullptr)) {
      dialog_purpose_ = DialogPurpose::ExportPng;
      dialog_.open(FileDialog::Mode::Save, "Export picture", settings_.last_directory, editor_.scenario().name + ".png",
                   {".png"});
    }
    if (ImGui::MenuItem("Export video (MP4, GIF)...", nullptr, false, !player_.empty() && !video_)) {
      dialog_purpose_ = DialogPurpose::ExportVideo;
      dialog_.open(FileDialog::Mode::Save, "Export video", settings_.last_directory, editor_.scenario().name + ".mp4",
                   {".mp4", ".gif"});
    }
    ImGui::Separator();
    if (ImGui::MenuItem("Quit", "Ctrl+Q")) glfwSetWindowShouldClose(glfwGetCurrentContext(), GLFW_TRUE);
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Edit")) {
    if (ImGui::MenuItem("Undo", "Ctrl+Z", false, editor_.can_undo())) undo();
    if (ImGui::MenuItem("Redo", "Ctrl+Y", false, editor_.can_redo())) redo();
    ImGui::Separator();
    for (Tool tool : kTools) {
      const std::string label(to_string(tool));
      if (ImGui::MenuItem(label.c_str(), nullptr, tool_ == tool)) tool_ = tool;
    }
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("View")) {
    if (ImGui::MenuItem("No overlay", nullptr, overlay_mode_ == OverlayMode::None)) overlay_mode_ = OverlayMode::None;
    if (ImGui::MenuItem("Greedy actions", nullptr, overlay_mode_ == OverlayMode::Policy)) {
      overlay_mode_ = OverlayMode::Policy;
    }
    if (ImGui::MenuItem("Value heat", nullptr, overlay_mode_ == OverlayMode::Value)) overlay_mode_ = OverlayMode::Value;
    overlay_step_ = -1;
    ImGui::Separator();
    ImGui::MenuItem("Training curves", nullptr, &show_curves_);
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Help")) {
    if (ImGui::MenuItem("Keyboard shortcuts", "F1")) show_shortcuts_ = true;
    ImGui::EndMenu();
  }
  ImGui::EndMainMenuBar();
}

void Lab::draw_popups() {
  if (std::optional<std::filesystem::path> path = dialog_.draw()) {
    switch (dialog_purpose_) {
      case DialogPurpose::OpenScenario: open_file(*path); break;
      case DialogPurpose::SaveScenario: save_scenario(*path); break;
      case DialogPurpose::SaveTrajectory: save_trajectory(*path); break;
      case DialogPurpose::SavePlanner: save_planner(*path); break;
      case DialogPurpose::ExportPng: export_png(*path); break;
      case DialogPurpose::ExportVideo: start_video(*path); break;
    }
  }

  if (ask_stop_training_) {
    ImGui::OpenPopup("Stop training?");
    ask_stop_training_ = false;
  }
  if (ImGui::BeginPopupModal("Stop training?", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::TextUnformatted("A planner is training on this field.");
    ImGui::TextUnformatted("What it learned belongs to the field as it is: stop training to edit it?");
    if (ImGui::Button("Stop training", ImVec2(140, 0))) {
      queue_.clear();
      session_.stop();
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Keep training", ImVec2(140, 0)) || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) {
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }

  if (show_new_field_) {
    ImGui::OpenPopup("New field");
    show_new_field_ = false;
  }
  if (ImGui::BeginPopupModal("New field", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::InputInt("width", &new_width_);
    ImGui::InputInt("height", &new_height_);
    new_width_ = std::clamp(new_width_, kMinFieldSide, kMaxFieldSide);
    new_height_ = std::clamp(new_height_, kMinFieldSide, kMaxFieldSide);
    if (ImGui::Button("Create", ImVec2(120, 0))) {
      new_field(new_width_, new_height_);
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel", ImVec2(120, 0))) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  }

  if (show_shortcuts_) {
    ImGui::OpenPopup("Keyboard shortcuts");
    show_shortcuts_ = false;
  }
  if (ImGui::BeginPopupModal("Keyboard shortcuts", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    const char* rows[][2] = {{"F  O  P  B  E", "fire, obstacle, PoI, base, erase tool"},
                             {"Ctrl+Z / Ctrl+Y", "undo / redo"},
                             {"Ctrl+O, Ctrl+S, Ctrl+Shift+S", "open, save, save as"},
                             {"T", "train the chosen planner"},
                             {"Space", "play / pause the episode"},
                             {"Left / Right", "step back / forward"},
                             {"Home / End", "jump to the start / end"},
                             {"F1", "this help"}};
    if (ImGui::BeginTable("##keys", 2, ImGuiTableFlags_SizingFixedFit)) {
      for (const auto& row : rows) {
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(row[0]);
        ImGui::TableNextColumn();
        ImGui::TextDisabled("%s", row[1]);
      }
      ImGui::EndTable();
    }
    if (ImGui::Button("Close", ImVec2(120, 0))) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  }
}

}  // namespace farlab::app
