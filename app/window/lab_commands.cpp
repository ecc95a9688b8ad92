// What the user can do in the lab, in one table: the menu, the keyboard and the buttons run these.
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <iterator>
#include <string>
#include <tuple>

#include "app/window/lab.h"

namespace farlab::app {

namespace {

// GLFW's key codes (the ImGui 1.86 GLFW backend indexes io.KeysDown by them), with their names.
constexpr Key key(int code, std::string_view name) { return {code, name}; }
const Key kF = key(GLFW_KEY_F, "F"), kO = key(GLFW_KEY_O, "O"), kP = key(GLFW_KEY_P, "P"), kB = key(GLFW_KEY_B, "B"),
          kE = key(GLFW_KEY_E, "E"), kS = key(GLFW_KEY_S, "S"), kQ = key(GLFW_KEY_Q, "Q"), kT = key(GLFW_KEY_T, "T"),
          kY = key(GLFW_KEY_Y, "Y"), kZ = key(GLFW_KEY_Z, "Z"), kSpace = key(GLFW_KEY_SPACE, "Space"),
          kLeft = key(GLFW_KEY_LEFT, "Left"), kRight = key(GLFW_KEY_RIGHT, "Right"), kHome = key(GLFW_KEY_HOME, "Home"),
          kEnd = key(GLFW_KEY_END, "End"), kF1 = key(GLFW_KEY_F1, "F1"), kX = key(GLFW_KEY_X, "X"),
          kA = key(GLFW_KEY_A, "A"), kPlus = key(GLFW_KEY_EQUAL, "+"), kMinus = key(GLFW_KEY_MINUS, "-"),
          k0 = key(GLFW_KEY_0, "0"), kR = key(GLFW_KEY_R, "R"), kG = key(GLFW_KEY_G, "G");

Shortcut ctrl(Key k, bool shift = false) { return {k, true, shift}; }
Shortcut held(Key k) { return {k, false, false, true}; }

}  // namespace

void Lab::add_commands() {
  CommandTable& c = commands_;
  const auto field = [this] { return document_.field() != nullptr; };
  const auto episode = [this] { return !player_.empty(); };
  const auto idle = [this, field] { return field() && !training_.running(); };

  c.add("new", "New field...", [this] { show_new_field_ = true; });
  c.add("open", "Open...", [this] { open_dialog(DialogPurpose::OpenScenario); }).on({ctrl(kO)});
  c.add("save", "Save", [this] { save_or_ask(); }).on({ctrl(kS)});
  c.add("save_as", "Save as...", [this] { open_dialog(DialogPurpose::SaveScenario); }).on({ctrl(kS, true)});
  c.add("save_trajectory", "Save trajectory...", [this] { open_dialog(DialogPurpose::SaveTrajectory); }).when(episode);
  c.add("save_planner", "Save trained planner...", [this] { open_dialog(DialogPurpose::SavePlanner); }).when([this] {
    return training_.has_planner_to_save(document_.field());
  });
  c.add("export_png", "Export picture (PNG)...", [this] { open_dialog(DialogPurpose::ExportPng); }).when(field);
  c.add("export_video", "Export video (MP4, GIF)...", [this] {
     open_dialog(DialogPurpose::ExportVideo);
   }).when([this, episode] { return episode() && !video_; });
  c.add("import_map", "Import map (text, PNG)...", [this] { open_dialog(DialogPurpose::ImportMap); });
  c.add("export_map", "Export map (text, PNG)...", [this] { open_dialog(DialogPurpose::ExportMap); }).when(field);
  c.add("quit", "Quit", [] { glfwSetWindowShouldClose(glfwGetCurrentContext(), GLFW_TRUE); }).on({ctrl(kQ)});

  c.add("undo", "Undo",
        [this] {
          if (may_edit()) document_.editor().undo();
        })
      .on({ctrl(kZ)})
      .when([this] { return document_.editor().can_undo(); });
  c.add("redo", "Redo",
        [this] {
          if (may_edit()) document_.editor().redo();
        })
      .on({ctrl(kY), ctrl(kZ, true)})
      .when([this] { return document_.editor().can_redo(); });
  const Key tool_keys[] = {kF, kO, kP, kB, kX, kE};
  const char* tool_labels[] = {"Fire", "Obstacle", "PoI", "Base", "No-fly", "Erase"};
  for (std::size_t i = 0; i < std::size(kTools); ++i) {
    const Tool tool = kTools[i];
    c.add("tool_" + std::string(to_string(tool)), tool_labels[i], [this, tool] { tool_ = tool; })
        .on({{tool_keys[i]}})
        .checked_when([this, tool] { return tool_ == tool; });
  }

  for (const auto& [id, label, choice] : {std::tuple{"overlay_none", "No overlay", OverlayMode::None},
                                          std::tuple{"overlay_policy", "Greedy actions", OverlayMode::Policy},
                                          std::tuple{"overlay_value", "Value heat", OverlayMode::Value}}) {
    const OverlayMode mode = choice;
    c.add(id, label, [this, mode] { overlay_mode_ = mode; }).checked_when([this, mode] {
      return overlay_mode_ == mode;
    });
  }
  c.add("overlay_arrival", "Fire arrival times", [this] { arrival_overlay_ = !arrival_overlay_; })
      .on({{kA}})
      .checked_when([this] { return arrival_overlay_; })
      .when([this] { return document_.field() && document_.field()->dynamic(); });
  c.add("overlay_forecast", "Fire forecast",
        [this] {
          forecast_overlay_ = !forecast_overlay_;
          if (!forecast_overlay_) forecast_.clear();
        })
      .on({{kR}})
      .checked_when([this] { return forecast_overlay_; })
      .when([this] { return document_.field() && document_.field()->dynamic(); });
  // From the menu or the keys the view zooms about the pane's centre.
  const auto zoom = [this](float factor) { zoom_.zoom_by(factor, {zoom_.pane().x / 2, zoom_.pane().y / 2}); };
  c.add("zoom_in", "Zoom in", [zoom] { zoom(1.5f); }).on({ctrl(kPlus)}).when([this] {
    return zoom_.zoom() < ViewZoom::kMax;
  });
  c.add("zoom_out", "Zoom out", [zoom] { zoom(1 / 1.5f); }).on({ctrl(kMinus)}).when([this] {
    return zoom_.zoom() > 1;
  });
  c.add("zoom_fit", "Fit the field", [this, zoom] { zoom(1 / zoom_.zoom()); }).on({ctrl(k0)}).when([this] {
    return zoom_.zoom() > 1;
  });
  for (Stencil stencil : kStencils) {
    const std::string name(to_string(stencil));
    c.add("shape_" + name, "Shape: " + name, [this, stencil] { shape_field(stencil); }).with_button(name).when([this] {
      return !training_.running();
    });
  }
  c.add("clear_no_fly", "Clear the no-fly cells", [this] {
     if (!may_edit()) return;
     Scenario s = document_.scenario();
     s.no_fly.clear();
     document_.editor().replace(std::move(s));
   }).when([this] { return !document_.scenario().no_fly.empty(); });
  c.add("tradeoffs", "Trade-offs", [this] { show_tradeoffs_ = !show_tradeoffs_; }).on({{kG}}).checked_when([this] {
    return show_tradeoffs_;
  });
  c.add("curves", "Training curves", [this] { show_curves_ = !show_curves_; }).checked_when([this] {
    return show_curves_;
  });

  c.add("train", "Train", [this] { start_training(); }).on({{kT}}).when(idle);
  c.add("oracle", "Oracle", [this] {
     TrainingRequest request;
     request.planner = "oracle";
     launch(request);
   }).when(idle);
  c.add("compare_all", "Compare all", [this] {
     // The deep planners' own budgets take minutes on a large field; a common cap keeps the
     // comparison interactive (the time is shown beside each result).
     const double seconds = choice_.seconds > 0 ? choice_.seconds : 120;
     if (std::optional<std::string> problem =
             training_.start_all(document_.field(), static_cast<std::uint64_t>(choice_.seed), seconds)) {
       return message(*problem, true);
     }
     curves_drawing_.mark_stale();
     overlay_.clear();
   }).when(idle);
  c.add("pause", "Pause", [this] { training_.pause(); }).when([this] {
    return training_.state() == TrainingState::Training;
  });
  c.add("resume", "Resume", [this] { training_.resume(); }).when([this] {
    return training_.state() == TrainingState::Paused;
  });
  c.add("stop", "Stop", [this] { training_.stop(); }).when([this] { return training_.running(); });

  c.add("play", "Play or pause", [this] { drive_player().toggle_play(); }).on({{kSpace}}).when(episode);
  c.add("to_start", "To the start", [this] { drive_player().to_start(); })
      .on({{kHome}})
      .when(episode)
      .with_button("|<");
  c.add("step_back", "Step back", [this] { drive_player().step_back(); })
      .on({held(kLeft)})
      .when(episode)
      .with_button("<");
  c.add("step_forward", "Step forward", [this] { drive_player().step_forward(); })
      .on({held(kRight)})
      .when(episode)
      .with_button(">");
  c.add("to_end", "To the end", [this] { drive_player().to_end(); }).on({{kEnd}}).when(episode).with_button(">|");

  c.add("shortcuts", "Keyboard shortcuts", [this] { show_shortcuts_ = true; }).on({{kF1}});
}

void Lab::menu_item(std::string_view id) {
  const Command& c = commands_.get(id);
  const std::string keys = c.keys();
  if (ImGui::MenuItem(c.label.c_str(), keys.empty() ? nullptr : keys.c_str(), c.checked && c.checked(), c.enabled())) {
    commands_.run(id);
  }
}

void Lab::command_checkbox(std::string_view id) {
  const Command& c = commands_.get(id);
  bool on = c.checked && c.checked();
  ImGui::BeginDisabled(!c.enabled());
  if (ImGui::Checkbox((c.label + "##" + c.id).c_str(), &on)) commands_.run(id);
  ImGui::EndDisabled();
  if (!c.keys().empty() && ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) {
    ImGui::SetTooltip("%s (%s)", c.label.c_str(), c.keys().c_str());
  }
}

bool Lab::command_button(std::string_view id, ImVec2 size, const char* text) {
  const Command& c = commands_.get(id);
  const std::string label = text ? text : c.button.empty() ? c.label : c.button;
  const bool on = c.checked && c.checked();
  ImGui::BeginDisabled(!c.enabled());
  if (on) ImGui::PushStyleColor(ImGuiCol_Button, ImGui::GetStyleColorVec4(ImGuiCol_ButtonActive));
  const bool pressed = ImGui::Button((label + "##" + c.id).c_str(), size);
  if (on) ImGui::PopStyleColor();
  ImGui::EndDisabled();
  // The command's whole name and keys, when the button does not show them already.
  const std::string keys = c.keys();
  const std::string full = keys.empty() ? c.label : c.label + " (" + keys + ")";
  if (label != full && ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) ImGui::SetTooltip("%s", full.c_str());
  return pressed && commands_.run(id);
}

void Lab::handle_shortcuts() {
  const ImGuiIO& io = ImGui::GetIO();
  if (io.WantTextInput || dialog_.is_open()) return;
  commands_.dispatch([](const Shortcut& s) { return ImGui::IsKeyPressed(s.key.code, s.repeat); }, io.KeyCtrl,
                     io.KeyShift);
}

void Lab::open_dialog(DialogPurpose purpose) {
  dialog_purpose_ = purpose;
  const std::string name = document_.scenario().name;
  const std::vector<std::string> json = {".json"};
  switch (purpose) {
    case DialogPurpose::OpenScenario:
      return dialog_.open(FileDialog::Mode::Open, "Open scenario or trajectory", settings_.last_directory, "", json);
    case DialogPurpose::SaveScenario:
      return dialog_.open(FileDialog::Mode::Save, "Save scenario", settings_.last_directory, name + ".json", json);
    case DialogPurpose::SaveTrajectory:
      return dialog_.open(FileDialog::Mode::Save, "Save trajectory", settings_.last_directory,
                          name + "-trajectory.json", json);
    case DialogPurpose::SavePlanner:
      return dialog_.open(FileDialog::Mode::Save, "Save trained planner", settings_.last_directory,
                          name + "-" + training_.request().planner + ".json", json);
    case DialogPurpose::ExportPng:
      return dialog_.open(FileDialog::Mode::Save, "Export picture", settings_.last_directory, name + ".png", {".png"});
    case DialogPurpose::ExportVideo:
      return dialog_.open(FileDialog::Mode::Save, "Export video", settings_.last_directory, name + ".mp4",
                          {".mp4", ".gif"});
    case DialogPurpose::ImportMap:
      return dialog_.open(FileDialog::Mode::Open, "Import map", settings_.last_directory, "", {".txt", ".png"});
    case DialogPurpose::ExportMap:
      return dialog_.open(FileDialog::Mode::Save, "Export map", settings_.last_directory, name + ".txt",
                          {".txt", ".png"});
  }
}

}  // namespace farlab::app
