#pragma once

#include <imgui.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/comparison.h"
#include "app/episode_player.h"
#include "app/field_editor.h"
#include "app/record_curves.h"
#include "app/settings.h"
#include "app/training_session.h"
#include "app/window/cached_drawing.h"
#include "app/window/figure_export.h"
#include "app/window/file_dialog.h"
#include "planners/registry.h"
#include "render/fonts.h"
#include "render/scene.h"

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

// The whole lab window: the field editor, the training session, the episode player and the
// comparison, drawn as Dear ImGui panels around the field view every frame.
class Lab {
 public:
  Lab(Settings settings, std::filesystem::path settings_file, const render::Fonts& fonts);
  ~Lab();

  // Opens a scenario or trajectory file; false (and a message shown) on failure. A preset
  // (assets/scenarios) opens as a template: not among the recent files, and Save asks for a
  // file of the user's own rather than overwrite it.
  enum class OpenAs { Document, Template };
  bool open_file(const std::filesystem::path& path, OpenAs as = OpenAs::Document);
  // Builds and draws one frame of the UI.
  void frame();
  // Whether something moves on its own (training, playback, a video being written), so the
  // window must keep drawing rather than wait for input.
  bool animating() const;
  // How long the last frame took to build, draw and present (not the wait for input before it).
  void record_frame_time(double seconds);
  // Settings to persist: window size and layout are filled in by the caller.
  Settings& settings() { return settings_; }
  void save_settings_now();

 private:
  // Panels.
  void draw_menu_bar();
  void draw_edit_panel();
  void draw_parameters_panel();
  void draw_training_panel();
  void draw_player_panel();
  void draw_compare_panel();
  void draw_field_view();
  void draw_curves_view();
  void draw_status_bar();
  void draw_popups();
  void handle_shortcuts();

  // Actions.
  void new_field(int width, int height);
  void random_field(int preset, int configuration, int seed);
  void save_scenario(const std::filesystem::path& path);
  void save_trajectory(const std::filesystem::path& path);
  void save_planner(const std::filesystem::path& path);
  // A trained planner of this field to save (training ended, stopped or paused).
  bool planner_to_save() const;
  void export_png(const std::filesystem::path& path);
  void start_video(const std::filesystem::path& path);
  // Starts the session on the field; false (and a message) when it cannot.
  bool launch(const TrainingRequest& request);
  void start_training();
  void start_next_queued();
  void run_oracle();
  void choose_planner(int planner, int preset);
  void load_episode(EpisodeRecord episode, std::string source);
  void show_run(std::size_t index);
  void undo();
  void redo();
  // The player as the user's controls drive it: from then on it no longer follows the live
  // greedy flight of a training, so that stepping through one is not undone a moment later.
  EpisodePlayer& drive_player() {
    follow_live_ = false;
    return player_;
  }
  // Editing while a planner trains on the field asks first; true when editing may go on.
  bool may_edit();

  // State kept in step with the editor and the session each frame.
  void sync_field();
  void sync_training();
  void refresh_overlay();
  render::SceneFigure current_figure() const;
  void message(std::string text, bool error = false);
  // The file dialogs open next in the folder of this file.
  void remember_folder(const std::filesystem::path& file);

  Settings settings_;
  std::filesystem::path settings_file_;
  render::Fonts fonts_;
  PlannerRegistry registry_;

  FieldEditor editor_;
  std::shared_ptr<const Field> field_;  // the editor's scenario, compiled; null when invalid
  std::uint64_t field_revision_ = ~std::uint64_t{0};
  std::string field_problem_;
  std::filesystem::path scenario_path_;
  std::uint64_t saved_revision_ = 0;
  Tool tool_ = Tool::Fire;
  bool painting_ = false;

  TrainingSession session_;
  TrainingChoice choice_;
  RecordCurves curves_;
  CachedDrawing curves_drawing_;
  TrainingSnapshot last_snapshot_;
  bool session_reported_ = true;  // the finished session's result is in the comparison

  EpisodePlayer player_;
  bool follow_live_ = true;
  OverlayMode overlay_mode_ = OverlayMode::None;
  std::optional<render::CellOverlay> overlay_;
  std::chrono::steady_clock::time_point overlay_time_{};
  int overlay_step_ = -1;

  Comparison comparison_;
  RunQueue queue_;
  std::optional<VideoExport> video_;

  FileDialog dialog_;
  enum class DialogPurpose { OpenScenario, SaveScenario, SaveTrajectory, SavePlanner, ExportPng, ExportVideo };
  DialogPurpose dialog_purpose_ = DialogPurpose::OpenScenario;

  bool ask_stop_training_ = false;
  bool show_new_field_ = false;
  bool show_shortcuts_ = false;
  int new_width_ = 8, new_height_ = 8;
  int random_preset_ = 0, random_configuration_ = 0, random_seed_ = 1;

  std::string message_;
  bool message_error_ = false;
  std::chrono::steady_clock::time_point message_time_{};
  std::chrono::steady_clock::time_point last_frame_{};
  // The longest frame of the last two seconds, shown in the status bar: training must never
  // make the window stutter.
  std::vector<std::pair<std::chrono::steady_clock::time_point, double>> recent_frames_;
  double worst_frame_seconds_ = 0;
  bool show_curves_ = true;
};

}  // namespace farlab::app
