// The menu bar (read from the command table) and the lab's modal questions and dialogs.
#include <fmt/format.h>
#include <imgui.h>

#include <filesystem>

#include "app/window/lab.h"

namespace farlab::app {

namespace {

std::filesystem::path asset_dir(const char* kind) { return std::filesystem::path(FARLAB_ASSET_DIR) / kind; }

}  // namespace

void Lab::draw_menu_bar() {
  if (!ImGui::BeginMainMenuBar()) return;
  if (ImGui::BeginMenu("File")) {
    menu_item("new");
    menu_item("open");
    if (ImGui::BeginMenu("Open preset")) {
      std::string error;
      const std::vector<std::string> json = {".json"}, text = {".txt"};
      for (const DirectoryEntry& e : list_directory(asset_dir("scenarios"), json, &error)) {
        if (!e.directory && ImGui::MenuItem(e.name.c_str()))
          open_file(asset_dir("scenarios") / e.name, OpenAs::Template);
      }
      ImGui::Separator();
      ImGui::TextDisabled("maps (SPEC section 8)");
      // Each map is there as text and as the PNG exported from it: the text stands for both.
      for (const DirectoryEntry& e : list_directory(asset_dir("maps"), text, &error)) {
        if (!e.directory && ImGui::MenuItem(e.name.c_str())) import_map(asset_dir("maps") / e.name);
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
    for (const char* id : {"save", "save_as", "save_trajectory", "save_planner"}) menu_item(id);
    ImGui::Separator();
    menu_item("import_map");
    menu_item("export_map");
    ImGui::Separator();
    menu_item("export_png");
    menu_item("export_video");
    ImGui::Separator();
    menu_item("quit");
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Edit")) {
    menu_item("undo");
    menu_item("redo");
    ImGui::Separator();
    for (Tool tool : kTools) menu_item("tool_" + std::string(to_string(tool)));
    ImGui::Separator();
    for (Stencil stencil : kStencils) menu_item("shape_" + std::string(to_string(stencil)));
    menu_item("clear_no_fly");
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("View")) {
    for (const char* id : {"overlay_none", "overlay_policy", "overlay_value"}) menu_item(id);
    menu_item("overlay_arrival");
    menu_item("overlay_forecast");
    ImGui::Separator();
    for (const char* id : {"zoom_in", "zoom_out", "zoom_fit"}) menu_item(id);
    ImGui::Separator();
    menu_item("curves");
    menu_item("tradeoffs");
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Train")) {
    for (const char* id : {"train", "oracle", "compare_all"}) menu_item(id);
    ImGui::Separator();
    for (const char* id : {"pause", "resume", "stop"}) menu_item(id);
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Episode")) {
    for (const char* id : {"play", "to_start", "step_back", "step_forward", "to_end"}) menu_item(id);
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Help")) {
    menu_item("shortcuts");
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
      case DialogPurpose::ImportMap: import_map(*path); break;
      case DialogPurpose::ExportMap: export_map(*path); break;
    }
  }

  if (ask_stop_training_) {
    ImGui::OpenPopup("Stop training?");
    ask_stop_training_ = false;
  }
  if (ImGui::BeginPopupModal("Stop training?", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::TextUnformatted("A planner is training on this field.");
    ImGui::TextUnformatted("What it learned belongs to the field as it is: stop training to edit it?");
    ImGui::TextDisabled("(Keep training while I edit, in the Train panel, goes on with the edited field instead.)");
    if (ImGui::Button("Stop training", ImVec2(140, 0))) {
      training_.stop();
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
    if (ImGui::BeginTable("##keys", 2, ImGuiTableFlags_SizingFixedFit)) {
      for (const Command& c : commands_.all()) {
        if (c.shortcuts.empty()) continue;
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(c.keys().c_str());
        ImGui::TableNextColumn();
        ImGui::TextDisabled("%s", c.label.c_str());
      }
      ImGui::EndTable();
    }
    if (ImGui::Button("Close", ImVec2(120, 0))) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  }
}

}  // namespace farlab::app
