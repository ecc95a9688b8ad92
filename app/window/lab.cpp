#include "app/window/lab.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "planners/planner_file.h"
#include "render/png_file.h"
#include "render/scene_figure.h"
#include "sim/atomic_write.h"
#include "sim/file_error.h"
#include "sim/generation.h"
#include "sim/presets.h"
#include "sim/scenario_file.h"
#include "sim/trajectory_file.h"

namespace farlab::app {

namespace {

// While training, the overlay follows the learner this often; more would slow a fast learner
// for a picture no one can read that quickly.
constexpr auto kOverlayRefresh = std::chrono::milliseconds(400);

bool is_trajectory_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  const nlohmann::json json = nlohmann::json::parse(in, nullptr, false);
  return json.is_object() && json.value("format", std::string()) == "farlab-trajectory/1";
}

}  // namespace

Lab::Lab(Settings settings, std::filesystem::path settings_file, const render::Fonts& fonts)
    : settings_(std::move(settings)),
      settings_file_(std::move(settings_file)),
      fonts_(fonts),
      editor_(generate_preset_scenario(presets()[0], presets()[0].configurations[0], 1)),
      session_(registry_) {
  register_builtin_planners(registry_);
  if (const std::optional<Tool> tool = tool_from_string(settings_.tool)) tool_ = *tool;
  overlay_mode_ = settings_.overlay == "policy"  ? OverlayMode::Policy
                  : settings_.overlay == "value" ? OverlayMode::Value
                                                 : OverlayMode::None;
  player_.set_speed(settings_.playback_speed);
  int planner = 0;
  for (std::size_t i = 0; i < registry_.all().size(); ++i) {
    if (registry_.all()[i].name == settings_.planner) planner = static_cast<int>(i);
  }
  int preset = 0;
  const std::vector<std::string>& presets_of = registry_.all()[planner].presets;
  for (std::size_t i = 0; i < presets_of.size(); ++i) {
    if (presets_of[i] == settings_.planner_preset) preset = static_cast<int>(i);
  }
  choose_planner(planner, preset);
  saved_revision_ = editor_.revision();
  sync_field();
}

Lab::~Lab() = default;

void Lab::remember_folder(const std::filesystem::path& file) {
  settings_.last_directory = std::filesystem::absolute(file).parent_path().string();
}

void Lab::message(std::string text, bool error) {
  message_ = std::move(text);
  message_error_ = error;
  message_time_ = std::chrono::steady_clock::now();
}

bool Lab::open_file(const std::filesystem::path& path, OpenAs as) {
  try {
    if (is_trajectory_file(path)) {
      Trajectory trajectory = read_trajectory_file(path);
      if (!may_edit()) return false;
      editor_.reset(trajectory.scenario);
      sync_field();
      load_episode(replay(*field_, trajectory.actions),
                   fmt::format("{} ({})", trajectory.planner, path.filename().string()));
      scenario_path_.clear();
    } else {
      Scenario scenario = read_scenario_file(path);
      if (!may_edit()) return false;
      editor_.reset(std::move(scenario));
      scenario_path_ = path;
      sync_field();
    }
    saved_revision_ = editor_.revision();
    if (as == OpenAs::Template) {
      scenario_path_.clear();
    } else {
      settings_.add_recent(std::filesystem::absolute(path).string());
      remember_folder(path);
    }
    message(fmt::format("opened {}", path.string()));
    return true;
  } catch (const std::exception& e) {
    message(e.what(), true);
    return false;
  }
}

void Lab::save_settings_now() {
  settings_.tool = std::string(to_string(tool_));
  settings_.overlay = overlay_mode_ == OverlayMode::Policy  ? "policy"
                      : overlay_mode_ == OverlayMode::Value ? "value"
                                                            : "none";
  settings_.playback_speed = player_.speed();
  settings_.planner = registry_.all()[choice_.planner].name;
  settings_.planner_preset = registry_.all()[choice_.planner].presets[choice_.preset];
  try {
    save_settings(settings_file_, settings_);
  } catch (const std::exception& e) {
    message(e.what(), true);
  }
}

void Lab::sync_field() {
  if (field_revision_ == editor_.revision()) return;
  field_revision_ = editor_.revision();
  try {
    field_ = std::make_shared<const Field>(editor_.scenario());
    field_problem_.clear();
  } catch (const std::exception& e) {
    field_.reset();
    field_problem_ = e.what();
  }
  // An episode, overlay and comparison belong to the field they were flown on.
  player_.clear();
  overlay_.reset();
  comparison_.clear();
  queue_.clear();
}

bool Lab::may_edit() {
  const TrainingState state = session_.state();
  if (state != TrainingState::Training && state != TrainingState::Paused) return true;
  ask_stop_training_ = true;
  return false;
}

void Lab::undo() {
  if (editor_.can_undo() && may_edit()) editor_.undo();
}

void Lab::redo() {
  if (editor_.can_redo() && may_edit()) editor_.redo();
}

void Lab::new_field(int width, int height) {
  if (!may_edit()) return;
  Scenario s;
  s.name = fmt::format("custom-{}x{}", width, height);
  s.width = width;
  s.height = height;
  s.params = editor_.scenario().params;
  editor_.replace(std::move(s));
  scenario_path_.clear();
}

void Lab::random_field(int preset, int configuration, int seed) {
  if (!may_edit()) return;
  const Preset& p = presets()[preset];
  editor_.replace(generate_preset_scenario(p, p.configurations[configuration], static_cast<std::uint64_t>(seed)));
  scenario_path_.clear();
}

void Lab::save_scenario(const std::filesystem::path& path) {
  try {
    write_scenario_file(path, editor_.scenario());
    scenario_path_ = path;
    saved_revision_ = editor_.revision();
    settings_.add_recent(std::filesystem::absolute(path).string());
    remember_folder(path);
    message(fmt::format("saved {}", path.string()));
  } catch (const std::exception& e) {
    message(e.what(), true);
  }
}

void Lab::save_trajectory(const std::filesystem::path& path) {
  if (player_.empty()) return message("no episode to save: train a planner or open a trajectory", true);
  try {
    write_trajectory_file(path, make_trajectory(player_.field(), player_.source(), player_.record()));
    remember_folder(path);
    message(fmt::format("saved {}", path.string()));
  } catch (const std::exception& e) {
    message(e.what(), true);
  }
}

bool Lab::planner_to_save() const {
  const TrainingState state = session_.state();
  return session_.field() == field_ && field_ &&
         (state == TrainingState::Finished || state == TrainingState::Stopped || state == TrainingState::Paused);
}

void Lab::save_planner(const std::filesystem::path& path) {
  if (!planner_to_save()) return message("no trained planner of this field to save", true);
  try {
    std::string text;
    session_.with_planner(
        [&](const Planner& planner) { text = planner_file_text(planner, session_.request().preset); });
    write_file_atomically(path, text);
    remember_folder(path);
    message(fmt::format("saved {} (farlab-headless render --planner-state draws its overlay)", path.string()));
  } catch (const std::exception& e) {
    message(e.what(), true);
  }
}

void Lab::export_png(const std::filesystem::path& path) {
  if (!field_) return message("the field is not valid: nothing to export", true);
  try {
    export_figure_png(path, current_figure(), 1024, 1024);
    remember_folder(path);
    message(fmt::format("wrote {}", path.string()));
  } catch (const std::exception& e) {
    message(e.what(), true);
  }
}

void Lab::start_video(const std::filesystem::path& path) {
  if (player_.empty()) return message("no episode to record: train a planner or open a trajectory", true);
  try {
    video_.emplace(path, player_.field_ptr(), player_.record(), player_.source(), 720, 720, 10.0);
    remember_folder(path);
  } catch (const std::exception& e) {
    message(e.what(), true);
  }
}

void Lab::choose_planner(int planner, int preset) {
  choice_.planner = planner;
  choice_.preset = preset;
  // The parameter texts of the preset, as the planner itself reports them.
  const PlannerInfo& info = registry_.all()[planner];
  choice_.parameters.clear();
  try {
    const auto field = std::make_shared<const Field>(editor_.scenario());
    const std::unique_ptr<Planner> made = info.make(field, 1, info.presets[preset]);
    for (const ParameterTable::Entry& e : made->parameters().entries()) {
      const std::string text = ParameterTable::text(e);
      choice_.parameters.push_back({e.name, e.doc, text, text, std::holds_alternative<bool*>(e.value)});
    }
  } catch (const std::exception&) {
    // An invalid field has no planner to ask; Train stays disabled until the field is valid.
  }
}

bool Lab::launch(const TrainingRequest& request) {
  if (!field_) {
    message("the field is not valid: " + field_problem_, true);
    return false;
  }
  try {
    session_.start(field_, request);
  } catch (const std::exception& e) {
    message(e.what(), true);
    return false;
  }
  session_reported_ = false;
  follow_live_ = true;
  curves_.reset({});
  curves_drawing_.mark_stale();
  last_snapshot_ = {};
  message(fmt::format("training {} ({})", request.planner, session_.request().preset));
  return true;
}

void Lab::start_training() {
  const PlannerInfo& info = registry_.all()[choice_.planner];
  TrainingRequest request;
  request.planner = info.name;
  request.preset = info.presets[choice_.preset];
  for (const ParameterText& p : choice_.parameters) {
    if (p.text != p.preset_text) request.parameters.emplace_back(p.name, p.text);
  }
  request.seed = static_cast<std::uint64_t>(choice_.seed);
  request.budget.episodes = choice_.episodes;
  request.budget.seconds = choice_.seconds;
  launch(request);
}

void Lab::start_next_queued() {
  while (std::optional<TrainingRequest> request = queue_.next()) {
    if (launch(*request)) return;
  }
}

void Lab::run_oracle() {
  TrainingRequest request;
  request.planner = "oracle";
  launch(request);
}

void Lab::load_episode(EpisodeRecord episode, std::string source) {
  if (!field_) return;
  player_.load(field_, std::move(episode), std::move(source));
  // The whole flight first; Home (or |<) replays it from the take-off.
  player_.to_end();
  overlay_.reset();
  overlay_step_ = -1;
}

void Lab::show_run(std::size_t index) {
  const std::span<const RunResult> runs = comparison_.results();
  if (index >= runs.size()) return;
  load_episode(runs[index].episode, fmt::format("{} ({})", runs[index].planner, runs[index].preset));
}

void Lab::sync_training() {
  TrainingSnapshot snapshot = session_.take_snapshot();
  if (!snapshot.new_records.empty()) {
    // The planner's own columns are known once it runs: the table takes them with its first rows.
    if (curves_.rows() == 0) curves_.reset(snapshot.extra_columns);
    curves_.append(snapshot.new_records);
    curves_drawing_.mark_stale();
  }
  const bool running = snapshot.state == TrainingState::Training || snapshot.state == TrainingState::Paused;
  // While training, the player shows the newest greedy flight, unless the user is stepping
  // through one.
  if (snapshot.greedy && running && follow_live_ && field_ && session_.field() == field_) {
    load_episode(std::move(*snapshot.greedy), fmt::format("{} ({}) after {} episodes", session_.request().planner,
                                                          session_.request().preset, snapshot.episode));
  }
  snapshot.new_records.clear();
  last_snapshot_ = std::move(snapshot);

  const TrainingState state = last_snapshot_.state;
  const bool ended = state == TrainingState::Finished || state == TrainingState::Stopped;
  if (ended && !session_reported_ && session_.field() == field_) {
    session_reported_ = true;
    session_.with_planner([&](const Planner& planner) {
      RunResult run = measure_run(planner, session_.request(), last_snapshot_.episode, last_snapshot_.seconds);
      load_episode(run.episode, fmt::format("{} ({})", run.planner, run.preset));
      message(fmt::format("{} ({}): CR {:.2f}  SR {:.2f}  EC {:.2f}  after {} episodes in {:.1f} s", run.planner,
                          run.preset, run.episode.metrics.coverage, run.episode.metrics.safety,
                          run.episode.metrics.energy, run.episodes, run.train_seconds));
      comparison_.add(std::move(run));
    });
    overlay_step_ = -1;
    if (!queue_.empty()) start_next_queued();
  } else if (state == TrainingState::Failed && !session_reported_) {
    session_reported_ = true;
    message("training failed: " + last_snapshot_.error, true);
    queue_.clear();
  }
}

void Lab::refresh_overlay() {
  if (overlay_mode_ == OverlayMode::None || !field_ || session_.field() != field_) {
    overlay_.reset();
    return;
  }
  const TrainingState state = session_.state();
  const bool live = state == TrainingState::Training;
  const auto now = std::chrono::steady_clock::now();
  const int step = player_.empty() ? 0 : player_.step();
  if (step == overlay_step_ && overlay_ && (!live || now - overlay_time_ < kOverlayRefresh)) return;
  // The planner is asked about the PoIs visited by the step shown.
  const EpisodeState at = player_.empty() ? start_episode(*field_) : player_.state();
  session_.with_planner([&](const Planner& planner) {
    const Inspection inspection = planner.inspect(at);
    overlay_ = render::CellOverlay{inspection.greedy, inspection.value};
  });
  overlay_step_ = step;
  overlay_time_ = now;
}

render::SceneFigure Lab::current_figure() const {
  render::SceneFigure figure =
      player_.empty() ? render::episode_figure(*field_, {}, "")
                      : render::episode_frame(player_.field(), player_.record(), player_.source(), player_.step());
  if (overlay_) {
    // The inspection holds both; the figure draws the one chosen (the tooltip shows both).
    figure.scene.overlay = overlay_;
    if (overlay_mode_ == OverlayMode::Policy) figure.scene.overlay->value.clear();
    if (overlay_mode_ == OverlayMode::Value) figure.scene.overlay->arrows.clear();
  }
  return figure;
}

void Lab::record_frame_time(double seconds) {
  const auto now = std::chrono::steady_clock::now();
  std::erase_if(recent_frames_, [&](const auto& f) { return now - f.first > std::chrono::seconds(2); });
  recent_frames_.emplace_back(now, seconds);
  worst_frame_seconds_ = 0;
  for (const auto& f : recent_frames_) worst_frame_seconds_ = std::max(worst_frame_seconds_, f.second);
}

bool Lab::animating() const {
  const TrainingState state = session_.state();
  return state == TrainingState::Training || player_.playing() || video_.has_value();
}

void Lab::frame() {
  const auto now = std::chrono::steady_clock::now();
  const double dt = last_frame_ == std::chrono::steady_clock::time_point{}
                        ? 0.0
                        : std::chrono::duration<double>(now - last_frame_).count();
  last_frame_ = now;

  sync_field();
  sync_training();
  if (player_.playing()) player_.advance(dt);
  refresh_overlay();
  if (video_) {
    try {
      if (!video_->advance(4)) {
        message(fmt::format("wrote {}", video_->output().string()));
        video_.reset();
      }
    } catch (const std::exception& e) {
      message(e.what(), true);
      video_.reset();
    }
  }

  handle_shortcuts();
  draw_menu_bar();

  const ImGuiViewport* viewport = ImGui::GetMainViewport();
  const float em = ImGui::GetFontSize();
  const float left = std::round(19 * em);
  const float right = std::round(24 * em);
  const float status = ImGui::GetFrameHeight() + 6;
  const ImVec2 origin = viewport->WorkPos;
  const ImVec2 size(viewport->WorkSize.x, viewport->WorkSize.y - status);
  const ImGuiWindowFlags panel = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                                 ImGuiWindowFlags_NoSavedSettings;

  ImGui::SetNextWindowPos(origin);
  ImGui::SetNextWindowSize(ImVec2(left, size.y));
  ImGui::Begin("Field", nullptr, panel);
  if (ImGui::BeginTabBar("##left")) {
    if (ImGui::BeginTabItem("Edit")) {
      draw_edit_panel();
      ImGui::EndTabItem();
    }
    if (ImGui::BeginTabItem("Parameters")) {
      draw_parameters_panel();
      ImGui::EndTabItem();
    }
    ImGui::EndTabBar();
  }
  ImGui::End();

  ImGui::SetNextWindowPos(ImVec2(origin.x + size.x - right, origin.y));
  ImGui::SetNextWindowSize(ImVec2(right, size.y));
  ImGui::Begin("Planner", nullptr, panel);
  draw_training_panel();
  draw_player_panel();
  draw_compare_panel();
  ImGui::End();

  const float centre_width = size.x - left - right;
  // A planner that does not learn by episodes (the oracle: one record) has no curves to show.
  const bool curves = show_curves_ && curves_.rows() > 1;
  const float curves_height = curves ? std::round(size.y * 0.45f) : 0;
  ImGui::SetNextWindowPos(ImVec2(origin.x + left, origin.y));
  ImGui::SetNextWindowSize(ImVec2(centre_width, size.y - curves_height));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
  ImGui::Begin("##field_view", nullptr, panel | ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoScrollbar);
  draw_field_view();
  ImGui::End();
  if (curves) {
    ImGui::SetNextWindowPos(ImVec2(origin.x + left, origin.y + size.y - curves_height));
    ImGui::SetNextWindowSize(ImVec2(centre_width, curves_height));
    ImGui::Begin("##curves_view", nullptr, panel | ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoScrollbar);
    draw_curves_view();
    ImGui::End();
  }
  ImGui::PopStyleVar();

  ImGui::SetNextWindowPos(ImVec2(origin.x, origin.y + size.y));
  ImGui::SetNextWindowSize(ImVec2(size.x, status));
  ImGui::Begin("##status", nullptr, panel | ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoScrollbar);
  draw_status_bar();
  ImGui::End();

  draw_popups();
}

}  // namespace farlab::app
