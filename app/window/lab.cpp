#include "app/window/lab.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <type_traits>
#include <variant>
#include <nlohmann/json.hpp>

#include "planners/planner_file.h"
#include "render/legend.h"
#include "render/map_file.h"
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

bool is_trajectory_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  const nlohmann::json json = nlohmann::json::parse(in, nullptr, false);
  return json.is_object() && json.value("format", std::string()).starts_with("farlab-trajectory/");
}

}  // namespace

Lab::Lab(Settings settings, std::filesystem::path settings_file, const render::Fonts& fonts)
    : settings_(std::move(settings)),
      settings_file_(std::move(settings_file)),
      fonts_(fonts),
      document_(generate_preset_scenario(presets()[0], presets()[0].configurations[0], 1)),
      training_(registry_) {
  register_builtin_planners(registry_);
  add_commands();
  if (const std::optional<Tool> tool = tool_from_string(settings_.tool)) tool_ = *tool;
  overlay_mode_ = settings_.overlay == "policy"  ? OverlayMode::Policy
                  : settings_.overlay == "value" ? OverlayMode::Value
                                                 : OverlayMode::None;
  player_.set_speed(settings_.playback_speed);
  choose_planner_named(settings_.planner, settings_.planner_preset);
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
      const AnyTrajectory any = read_any_trajectory_file(path);
      if (!may_edit()) return false;
      std::visit(
          [&](const auto& trajectory) {
            document_.open(trajectory.scenario, {});
            sync();
            if (!document_.field()) return;
            const Field& field = *document_.field();
            FlownEpisode flown;
            if constexpr (std::is_same_v<std::decay_t<decltype(trajectory)>, FleetTrajectory>)
              flown = replay_trajectory(field, trajectory);
            else
              flown = replay(field, trajectory.actions);
            // Not replaced by the live flight of a training that goes on (keep training while I edit).
            show_flight(drive_player(), document_.field(), std::move(flown),
                        fmt::format("{} ({})", trajectory.planner, path.filename().string()));
          },
          any);
    } else {
      Scenario scenario = read_scenario_file(path);
      if (!may_edit()) return false;
      document_.open(std::move(scenario), as == OpenAs::Template ? std::filesystem::path() : path);
      sync();
    }
    if (as == OpenAs::Document) {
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
  settings_.planner_preset = registry_.all()[choice_.planner].presets[choice_.preset].name;
  try {
    save_settings(settings_file_, settings_);
  } catch (const std::exception& e) {
    message(e.what(), true);
  }
}

void Lab::sync() {
  if (!document_.sync()) return;
  // An episode, overlay and comparison belong to the field they were flown on.
  player_.clear();
  overlay_.clear();
  forecast_.clear();
  training_.field_changed();
  if (settings_.keep_training && training_.running() && document_.field()) training_.continue_on(document_.field());
  preview_.show(document_.field());
}

bool Lab::may_edit() {
  if (!training_.running() || settings_.keep_training) return true;
  ask_stop_training_ = true;
  return false;
}

EpisodePlayer& Lab::drive_player() {
  training_.follow_live(false);
  return player_;
}

void Lab::new_field(int width, int height) {
  if (!may_edit()) return;
  Scenario s;
  s.name = fmt::format("custom-{}x{}", width, height);
  s.width = width;
  s.height = height;
  s.params = document_.scenario().params;
  document_.replace(std::move(s));
}

void Lab::random_field(int preset, int configuration, int seed) {
  if (!may_edit()) return;
  const Preset& p = presets()[preset];
  document_.replace(generate_preset_scenario(p, p.configurations[configuration], static_cast<std::uint64_t>(seed)));
}

void Lab::shape_field(Stencil stencil) {
  if (!may_edit()) return;
  if (std::optional<Scenario> shaped = apply_stencil(document_.scenario(), stencil)) {
    document_.editor().replace(std::move(*shaped));
  } else {
    message(fmt::format("the {} leaves no free cell for the base", to_string(stencil)), true);
  }
}

void Lab::import_map(const std::filesystem::path& path) {
  try {
    Scenario scenario = render::read_map_file(path);
    if (!may_edit()) return;
    document_.replace(std::move(scenario));
    remember_folder(path);
    message(fmt::format("imported {}", path.string()));
  } catch (const std::exception& e) {
    message(e.what(), true);
  }
}

void Lab::export_map(const std::filesystem::path& path) {
  write_out(path, [&] { render::write_map_file(path, document_.scenario()); });
}

void Lab::save_or_ask() {
  if (document_.path().empty()) {
    open_dialog(DialogPurpose::SaveScenario);
  } else {
    save_scenario(document_.path());
  }
}

void Lab::write_out(const std::filesystem::path& path, const std::function<void()>& write, bool announce) {
  try {
    write();
    remember_folder(path);
    if (announce) message(fmt::format("wrote {}", path.string()));
  } catch (const std::exception& e) {
    message(e.what(), true);
  }
}

void Lab::save_scenario(const std::filesystem::path& path) {
  write_out(path, [&] {
    document_.save(path);
    settings_.add_recent(std::filesystem::absolute(path).string());
  });
}

void Lab::save_trajectory(const std::filesystem::path& path) {
  if (player_.empty()) return message("no episode to save: train a planner or open a trajectory", true);
  // A lone flight is written as farlab-trajectory/1 or /2, a fleet's as /3.
  write_out(path, [&] {
    std::visit(
        [&](const auto& flown) { write_trajectory_file(path, make_trajectory(player_.field(), player_.source(), flown)); },
        player_.episode());
  });
}

void Lab::save_planner(const std::filesystem::path& path) {
  if (!training_.has_planner_to_save(document_.field())) {
    return message("no trained planner of this field to save", true);
  }
  write_out(
      path,
      [&] {
        write_file_atomically(path, training_.planner_file_text());
        message(fmt::format("wrote {} (farlab-headless render --planner-state draws its overlay)", path.string()));
      },
      false);
}

void Lab::export_png(const std::filesystem::path& path) {
  if (!document_.field()) return message("the field is not valid: nothing to export", true);
  write_out(path, [&] { export_figure_png(path, current_figure(), 1024, 1024); });
}

void Lab::start_video(const std::filesystem::path& path) {
  if (player_.empty()) return message("no episode to record: train a planner or open a trajectory", true);
  // Announced when the last frame is in.
  write_out(
      path, [&] { video_.emplace(path, player_.field_ptr(), player_.episode(), player_.source(), 720, 720, 10.0); },
      false);
}

void Lab::choose_planner(int planner, int preset) {
  choice_.planner = planner;
  choice_.preset = preset;
  planned_at_once_.reset();
  // The parameter texts of the preset, from the registry's spec.
  const PlannerInfo& info = registry_.all()[planner];
  const PlannerValues values = info.values(info.presets[preset].name);
  choice_.parameters.clear();
  for (std::size_t i = 0; i < values.spec().size(); ++i) {
    const ParameterSpec& s = values.spec()[i];
    const std::string text = PlannerValues::text(values.values()[i]);
    choice_.parameters.push_back({s.name, s.doc, text, text, std::holds_alternative<bool>(s.default_value)});
  }
}

void Lab::launch(const TrainingRequest& request) {
  if (std::optional<std::string> problem = training_.start(document_.field(), request)) {
    return message(document_.field() ? *problem : "the field is not valid: " + document_.problem(), true);
  }
  curves_drawing_.mark_stale();
  overlay_.clear();
  message(fmt::format("training {} ({})", request.planner, training_.request().preset));
}

bool Lab::choose_planner_named(std::string_view planner, std::string_view preset) {
  const std::span<const PlannerInfo> planners = registry_.all();
  const auto info =
      std::find_if(planners.begin(), planners.end(), [&](const PlannerInfo& p) { return p.name == planner; });
  const int index = info == planners.end() ? 0 : static_cast<int>(info - planners.begin());
  const std::vector<PlannerPreset>& presets_of = planners[index].presets;
  const auto named =
      std::find_if(presets_of.begin(), presets_of.end(), [&](const PlannerPreset& p) { return p.name == preset; });
  choose_planner(index, named == presets_of.end() ? 0 : static_cast<int>(named - presets_of.begin()));
  return info != planners.end() && (preset.empty() || named != presets_of.end());
}

bool Lab::train(std::string_view planner, std::string_view preset) {
  if (!choose_planner_named(planner, preset)) return false;
  start_training();
  return training_.running() || training_.state() == TrainingState::Finished;
}

void Lab::plan_at_once() {
  const std::shared_ptr<const Field>& field = document_.field();
  if (!registry_.all()[choice_.planner].plans_at_once || !field || field == planned_at_once_) return;
  if (training_.running()) return;  // the next frame after it ends
  // Once per field, whatever comes of it: a failure is reported once, not every frame.
  planned_at_once_ = field;
  if (!training_.trained_on(field)) start_training();
}

void Lab::start_training() {
  const PlannerInfo& info = registry_.all()[choice_.planner];
  TrainingRequest request;
  request.planner = info.name;
  request.preset = info.presets[choice_.preset].name;
  for (const ParameterText& p : choice_.parameters) {
    if (p.text != p.preset_text) request.parameters.emplace_back(p.name, p.text);
  }
  request.seed = static_cast<std::uint64_t>(choice_.seed);
  request.budget.episodes = choice_.episodes;
  request.budget.seconds = choice_.seconds;
  launch(request);
}

void Lab::show_run(std::size_t index) {
  const std::span<const RunResult> runs = training_.comparison().results();
  if (index >= runs.size() || !document_.field()) return;
  show_flight(player_, document_.field(), runs[index].episode,
              fmt::format("{} ({})", runs[index].planner, runs[index].preset));
}

void Lab::refresh_overlay() {
  const std::shared_ptr<const Field>& field = document_.field();
  if (overlay_mode_ == OverlayMode::None || !training_.trained_on(field)) return;
  // The planner is asked about the PoIs visited by the step shown.
  const EpisodeState at = player_.empty() ? start_episode(*field) : player_.state();
  const bool live = training_.state() == TrainingState::Training;
  if (std::optional<EpisodeState> ask = overlay_.request(at, live, std::chrono::steady_clock::now())) {
    training_.request_inspection(*ask);
  }
}

render::SceneFigure Lab::current_figure() const {
  render::SceneFigure figure =
      player_.empty() ? render::episode_figure(*document_.field(), {}, "")
                      : frame_of(player_.field(), player_.episode(), player_.source(), player_.step());
  if (player_.empty() && !preview_.empty() && preview_.tick() > 0) {
    figure.scene.state = preview_.state();
    figure.subtitle += fmt::format("{}fire after step {} (tick {}), {} PoIs lost", figure.subtitle.empty() ? "" : "; ",
                                   preview_.step(), preview_.tick(), preview_.state().lost_count);
  }
  figure.scene.arrival = arrival_overlay_ && document_.field()->dynamic();
  if (forecast_overlay_ && forecast_.shown()) figure.scene.forecast = *forecast_.shown();
  const CellOverlay* inspection = overlay_.inspection();
  if (inspection && overlay_mode_ != OverlayMode::None && training_.trained_on(document_.field())) {
    // The inspection holds both; the figure draws the one chosen (the tooltip shows both).
    figure.scene.overlay = *inspection;
    if (overlay_mode_ == OverlayMode::Policy) figure.scene.overlay->value.clear();
    if (overlay_mode_ == OverlayMode::Value) figure.scene.overlay->greedy.clear();
  }
  // The legend is the episode's (steady from step to step): what the preview, the overlays or a
  // PoI lost later add to the scene shown is added to it.
  for (render::LegendItem& item : render::scene_legend(figure.scene)) {
    const bool listed = std::any_of(figure.legend.begin(), figure.legend.end(),
                                    [&](const render::LegendItem& i) { return i.symbol == item.symbol; });
    if (!listed) figure.legend.push_back(std::move(item));
  }
  return figure;
}

void Lab::record_frame_time(double seconds) {
  frame_times_.record(seconds, std::chrono::steady_clock::now(), to_string(training_.state()));
}

bool Lab::animating() const {
  return training_.state() == TrainingState::Training || player_.playing() || video_.has_value() ||
         forecast_.pending() || (show_tradeoffs_ && front_.pending());
}

void Lab::frame() {
  const auto now = std::chrono::steady_clock::now();
  const double dt = last_frame_ == std::chrono::steady_clock::time_point{}
                        ? 0.0
                        : std::chrono::duration<double>(now - last_frame_).count();
  last_frame_ = now;

  sync();
  const TrainingNews news = training_.update(document_.field(), player_);
  if (news.curves_grew) curves_drawing_.mark_stale();
  if (!news.message.empty()) message(news.message, news.error);
  if (news.ended) overlay_.refresh();
  if (auto answer = training_.take_inspection()) overlay_.receive(std::move(*answer));
  if (player_.playing()) player_.advance(dt);
  refresh_overlay();
  refresh_forecast();
  refresh_front();
  plan_at_once();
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
    if (ImGui::BeginTabItem("Dynamics")) {
      draw_dynamics_panel();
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

  draw_centre(ImVec2(origin.x + left, origin.y), ImVec2(size.x - left - right, size.y));

  ImGui::SetNextWindowPos(ImVec2(origin.x, origin.y + size.y));
  ImGui::SetNextWindowSize(ImVec2(size.x, status));
  ImGui::Begin("##status", nullptr, panel | ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoScrollbar);
  draw_status_bar();
  ImGui::End();

  draw_tradeoffs_window();
  draw_popups();
}

}  // namespace farlab::app
