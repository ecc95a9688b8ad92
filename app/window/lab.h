#pragma once

#include <imgui.h>

#include <chrono>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "app/command_table.h"
#include "app/document.h"
#include "app/episode_player.h"
#include "app/fire_preview.h"
#include "app/forecast_view.h"
#include "app/frame_times.h"
#include "app/front_view.h"
#include "app/overlay_cache.h"
#include "app/settings.h"
#include "app/stencil.h"
#include "app/training_controller.h"
#include "app/view_zoom.h"
#include "app/window/cached_drawing.h"
#include "app/window/figure_export.h"
#include "app/window/file_dialog.h"
#include "planners/registry.h"
#include "render/fonts.h"
#include "render/scene_figure.h"

namespace farlab::app {

enum class OverlayMode { None, Policy, Value };

// A planner parameter as the training panel edits it.
struct ParameterText {
  std::string name;
  std::string doc;
  std::string preset_text;  // the preset's value
  std::string text;         // as edited
  bool boolean = false;
};

// What the training panel is set to before Train is pressed.
struct TrainingChoice {
  int planner = 0;  // index into the registry
  int preset = 0;   // index into the planner's presets
  std::vector<ParameterText> parameters;
  int seed = 1;
  int episodes = 0;   // 0: the preset's own
  float seconds = 0;  // 0: no limit
};

// The lab window: the panels, menus and views of Dear ImGui around the document (the scenario
// edited), the training, the episode player and the overlay, each a plain class of app/; what
// the user can do is one table of commands read by the menu, the keyboard and the buttons.
class Lab {
 public:
  Lab(Settings settings, std::filesystem::path settings_file, const render::Fonts& fonts);
  ~Lab();

  // Opens a scenario or trajectory file; false (and a message shown) on failure. A preset
  // (assets/scenarios) opens as a template: not among the recent files, and Save asks for a
  // file of the user's own rather than overwrite it.
  enum class OpenAs { Document, Template };
  bool open_file(const std::filesystem::path& path, OpenAs as = OpenAs::Document);
  // Chooses a planner and preset by name (empty: its first) and trains it as Train does; false
  // for an unknown name (the first planner is then chosen) or a training that cannot start.
  bool train(std::string_view planner, std::string_view preset);
  // Builds and draws one frame of the UI.
  void frame();
  // Whether something moves on its own (training, playback, a video being written), so the
  // window must keep drawing rather than wait for input.
  bool animating() const;
  // How long the last frame took to build, draw and present (not the wait for input before it).
  void record_frame_time(double seconds);
  // Logs every frame's time to `path` (FrameTimes::log_to).
  void log_frame_times(const std::filesystem::path& path) { frame_times_.log_to(path); }
  // Settings to persist: window size and layout are filled in by the caller.
  Settings& settings() { return settings_; }
  void save_settings_now();

 private:
  // Commands (lab_commands.cpp) and the widgets that run them.
  void add_commands();
  void menu_item(std::string_view id);
  // A button running the command; `text` replaces its button text (a label that changes).
  bool command_button(std::string_view id, ImVec2 size = ImVec2(0, 0), const char* text = nullptr);
  // A checkbox running a toggle command.
  void command_checkbox(std::string_view id);

  // Panels.
  void draw_menu_bar();
  void draw_edit_panel();
  void draw_parameters_panel();
  void draw_dynamics_panel();
  void draw_training_panel();
  void draw_player_panel();
  void draw_lone_uav_rows();  // the player's UAV at the step shown
  void draw_fleet_rows();     // each UAV of a fleet at the joint step shown
  // The player's Forecast toggle and its members and ticks (lab_forecast_panel.cpp).
  void draw_forecast_controls();
  void draw_compare_panel();
  // The field's exact front with the runs' flights on it (lab_tradeoffs_window.cpp).
  void draw_tradeoffs_window();
  void draw_centre(ImVec2 min, ImVec2 size);
  void draw_field_view();
  void draw_curves_view();
  void draw_status_bar();
  void draw_popups();
  void handle_shortcuts();

  // Actions.
  enum class DialogPurpose {
    OpenScenario,
    SaveScenario,
    SaveTrajectory,
    SavePlanner,
    ExportPng,
    ExportVideo,
    ImportMap,
    ExportMap
  };
  void open_dialog(DialogPurpose purpose);
  void save_or_ask();
  // Runs `write` for a file the user chose: its folder is remembered, "wrote PATH" said (unless
  // not `announce`), and what it throws shown as an error.
  void write_out(const std::filesystem::path& path, const std::function<void()>& write, bool announce = true);
  void new_field(int width, int height);
  void random_field(int preset, int configuration, int seed);
  // The field's area made the stencil's shape (apply_stencil), as one undo step.
  void shape_field(Stencil stencil);
  // A text or PNG map (SPEC section 8) as the scenario, one undo step; it has no file yet.
  void import_map(const std::filesystem::path& path);
  void export_map(const std::filesystem::path& path);
  void save_scenario(const std::filesystem::path& path);
  void save_trajectory(const std::filesystem::path& path);
  void save_planner(const std::filesystem::path& path);
  void export_png(const std::filesystem::path& path);
  void start_video(const std::filesystem::path& path);
  // Starts a training on the field (or reports why not).
  void launch(const TrainingRequest& request);
  void start_training();
  // A planner that plans at once (PlannerInfo::plans_at_once) flies each new field, or the field
  // when it is chosen, without Train.
  void plan_at_once();
  void choose_planner(int planner, int preset);
  // By name; true when both were known (else the first of each).
  bool choose_planner_named(std::string_view planner, std::string_view preset);
  void show_run(std::size_t index);
  // The player as the user's controls drive it: from then on it no longer follows the live
  // greedy flight of a training, so that stepping through one is not undone a moment later.
  EpisodePlayer& drive_player();
  // Editing while a planner trains on the field asks first; true when editing may go on.
  bool may_edit();

  // State kept in step with the document and the training each frame.
  void sync();
  void refresh_overlay();
  // Asks for the forecast of the state on screen while the overlay is on (lab_forecast_panel.cpp).
  void refresh_forecast();
  // The tooltip's lines for a cell: its chance of fire and its PoI's of being lost, if forecast.
  void forecast_tooltip(int cell) const;
  // Asks for the front of the field while the Trade-offs window is open (lab_tradeoffs_window.cpp).
  void refresh_front();
  render::SceneFigure current_figure() const;
  void message(std::string text, bool error = false);
  // The file dialogs open next in the folder of this file.
  void remember_folder(const std::filesystem::path& file);

  Settings settings_;
  std::filesystem::path settings_file_;
  render::Fonts fonts_;
  PlannerRegistry registry_;
  CommandTable commands_;

  Document document_;
  Tool tool_ = Tool::Fire;
  bool painting_ = false;

  TrainingController training_;
  TrainingChoice choice_;
  CachedDrawing curves_drawing_;

  EpisodePlayer player_;
  FirePreview preview_;
  bool arrival_overlay_ = false;
  ViewZoom zoom_;
  OverlayMode overlay_mode_ = OverlayMode::None;
  OverlayCache overlay_;
  bool forecast_overlay_ = false;
  ForecastRequest forecast_request_;
  ForecastView forecast_;
  bool show_tradeoffs_ = false;
  FrontView front_;

  std::optional<VideoExport> video_;
  FileDialog dialog_;
  DialogPurpose dialog_purpose_ = DialogPurpose::OpenScenario;

  bool ask_stop_training_ = false;
  std::shared_ptr<const Field> planned_at_once_;  // the field plan_at_once last flew; none after a choice
  bool show_new_field_ = false;
  bool show_shortcuts_ = false;
  int new_width_ = 8, new_height_ = 8;
  int random_preset_ = 0, random_configuration_ = 0, random_seed_ = 1;

  std::string message_;
  bool message_error_ = false;
  std::chrono::steady_clock::time_point message_time_{};
  std::chrono::steady_clock::time_point last_frame_{};
  FrameTimes frame_times_;
  bool show_curves_ = true;
  float curves_share_ = 0.4f;  // of the centre's height, set by the splitter above the curves
};

}  // namespace farlab::app
