// The right-hand panels: choosing and training a planner, the episode player, and the
// comparison of planners on the field.
#include <fmt/format.h>
#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cmath>
#include <span>
#include <string>

#include "app/window/lab.h"
#include "planners/oracle/oracle_objective.h"
#include "render/palette.h"
#include "sim/action_words.h"

namespace farlab::app {

namespace {

bool running(TrainingState state) { return state == TrainingState::Training || state == TrainingState::Paused; }

std::string duration_text(double seconds) {
  if (seconds < 60) return fmt::format("{:.1f} s", seconds);
  return fmt::format("{}:{:02}", static_cast<int>(seconds) / 60, static_cast<int>(seconds) % 60);
}

const char* event_name(StepEvent event) {
  switch (event) {
    case StepEvent::Blind: return "blind (r_pow)";
    case StepEvent::OutOfField: return "out of field (r_pow)";
    case StepEvent::Collision: return "collision (r_col)";
    case StepEvent::Visit: return "PoI visited (r_poi)";
    case StepEvent::Landed: return "landed (r_end)";
    case StepEvent::Hover: return "hover (r_pow)";
  }
  return "";
}

const ImVec4 kShieldColor(0.95f, 0.65f, 0.15f, 1);

// Under the scrub slider just drawn: a tick where the way-home shield overrode the policy, at
// that step's place along the slider, so that a user finds them without scrubbing through.
void draw_shielded_marks(std::span<const int> shielded, int steps) {
  if (shielded.empty() || steps <= 0) return;
  const ImVec2 min = ImGui::GetItemRectMin(), max = ImGui::GetItemRectMax();
  const float height = 0.25f * (max.y - min.y);
  ImDrawList* dl = ImGui::GetWindowDrawList();
  for (int step : shielded) {
    const float x = min.x + (max.x - min.x) * static_cast<float>(step) / static_cast<float>(steps);
    dl->AddLine(ImVec2(x, max.y - height), ImVec2(x, max.y), ImGui::GetColorU32(kShieldColor), 2.0f);
  }
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("%zu steps where the way-home shield overrode the policy (marked)", shielded.size());
}

}  // namespace

void Lab::draw_training_panel() {
  if (!ImGui::CollapsingHeader("Train", ImGuiTreeNodeFlags_DefaultOpen)) return;
  const TrainingState state = training_.state();
  const bool busy = running(state);
  const std::span<const PlannerInfo> planners = registry_.all();

  ImGui::BeginDisabled(busy);
  ImGui::SetNextItemWidth(-5 * ImGui::GetFontSize());
  if (ImGui::BeginCombo("planner", planners[choice_.planner].name.c_str())) {
    for (std::size_t i = 0; i < planners.size(); ++i) {
      if (ImGui::Selectable(planners[i].name.c_str(), static_cast<int>(i) == choice_.planner)) {
        choose_planner(static_cast<int>(i), 0);
      }
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", planners[i].description.c_str());
    }
    ImGui::EndCombo();
  }
  const std::vector<PlannerPreset>& presets = planners[choice_.planner].presets;
  ImGui::SetNextItemWidth(-5 * ImGui::GetFontSize());
  if (ImGui::BeginCombo("preset", presets[choice_.preset].name.c_str())) {
    for (std::size_t i = 0; i < presets.size(); ++i) {
      if (ImGui::Selectable(presets[i].name.c_str(), static_cast<int>(i) == choice_.preset)) {
        choose_planner(choice_.planner, static_cast<int>(i));
      }
    }
    ImGui::EndCombo();
  }
  ImGui::SetNextItemWidth(7 * ImGui::GetFontSize());
  ImGui::InputInt("seed", &choice_.seed);
  choice_.seed = std::max(choice_.seed, 0);
  ImGui::SetNextItemWidth(7 * ImGui::GetFontSize());
  ImGui::InputInt("episodes", &choice_.episodes, 1000, 10000);
  choice_.episodes = std::max(choice_.episodes, 0);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("0: the preset's own budget (GA: generations)");
  ImGui::SetNextItemWidth(7 * ImGui::GetFontSize());
  ImGui::InputFloat("seconds", &choice_.seconds, 5, 30, "%.0f");
  choice_.seconds = std::max(choice_.seconds, 0.0f);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("0: no time limit; whichever budget runs out first ends training");
  if (ImGui::TreeNode("Parameters")) {
    for (ParameterText& p : choice_.parameters) {
      ImGui::SetNextItemWidth(8 * ImGui::GetFontSize());
      if (p.boolean) {
        bool on = p.text == "true";
        if (ImGui::Checkbox(p.name.c_str(), &on)) p.text = on ? "true" : "false";
      } else {
        ImGui::InputText(p.name.c_str(), &p.text);
      }
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s\npreset: %s", p.doc.c_str(), p.preset_text.c_str());
    }
    if (ImGui::Button("Preset values")) choose_planner(choice_.planner, choice_.preset);
    ImGui::TreePop();
  }
  ImGui::EndDisabled();

  const float spacing = ImGui::GetStyle().ItemSpacing.x;
  const ImVec2 button(std::floor((ImGui::GetContentRegionAvail().x - 2 * spacing) / 3), 0);
  if (!busy) {
    command_button("train", button, "Train (T)");
    ImGui::SameLine();
    command_button("oracle", button);
    if (ImGui::IsItemHovered()) {
      // On a spreading fire the oracle knows the realisation no crew knows (SPEC section 11).
      ImGui::SetTooltip("%s", document_.scenario().dynamics
                                  ? "The clairvoyant ceiling: the best flight for this realisation of the fire,\n"
                                    "planned knowing how it will burn (no planner without foresight can)"
                                  : "The best route any planner could fly (exact up to 20 PoIs)");
    }
    ImGui::SameLine();
    command_button("compare_all", button);
    if (ImGui::IsItemHovered()) {
      ImGui::SetTooltip(
          "Train every planner on this field in turn (its default preset, at most 2 minutes\n"
          "each unless seconds is set) and list the results in Compare");
    }
  } else {
    command_button(state == TrainingState::Paused ? "resume" : "pause", button);
    ImGui::SameLine();
    command_button("stop", button);
  }
  if (ImGui::Checkbox("Keep training while I edit", &settings_.keep_training)) save_settings_now();
  if (ImGui::IsItemHovered()) {
    ImGui::SetTooltip(
        "An edit of the field does not stop the planner: at its next episode it goes on\n"
        "with the edited field, keeping what it learned where that still fits");
  }

  const TrainingSnapshot& s = training_.snapshot();
  const TrainingRequest& request = training_.request();
  if (state != TrainingState::Idle) {
    const float fraction = s.total_episodes > 0 ? static_cast<float>(s.episode) / s.total_episodes : 0.0f;
    const std::string overlay_text = fmt::format("{} / {}", s.episode, s.total_episodes);
    ImGui::ProgressBar(std::clamp(fraction, 0.0f, 1.0f), ImVec2(-1, 0), overlay_text.c_str());
    ImGui::Text("%s %s (%s): %s, %.0f episodes/s", std::string(to_string(state)).c_str(), request.planner.c_str(),
                request.preset.empty() ? "default" : request.preset.c_str(), duration_text(s.seconds).c_str(),
                s.episodes_per_second);
    if (training_.queued() > 0) ImGui::TextDisabled("%zu more planners queued", training_.queued());
    if (state == TrainingState::Failed) ImGui::TextColored(ImVec4(0.95f, 0.35f, 0.3f, 1), "%s", s.error.c_str());
  }
}

void Lab::draw_lone_uav_rows() {
  const Cell cell = player_.cell();
  ImGui::Text("step %d of %d   UAV (%d, %d)", player_.step(), player_.steps(), cell.x, cell.y);
  const double ce = player_.field().params().CE;
  ImGui::Text("battery %.3f of %.3g", player_.battery(), ce);
  ImGui::ProgressBar(static_cast<float>(std::clamp(player_.battery() / ce, 0.0, 1.0)), ImVec2(-1, 0), "");
  if (const StepResult* r = player_.last_result()) {
    const std::optional<Action> a = player_.last_action();
    ImGui::Text("action %s   reward %+.4f", a ? action_word(*a) : "-", r->reward);
    ImGui::TextDisabled("%s, energy %.3f", event_name(r->event), r->energy);
    if (player_.last_shielded())
      ImGui::TextColored(kShieldColor, "shield: the policy's action would have closed the way home");
  } else {
    ImGui::TextDisabled("at the start, on the base");
  }
}

void Lab::draw_fleet_rows() {
  ImGui::Text("joint step %d of %d   %d UAVs", player_.step(), player_.steps(), player_.uavs());
  if (player_.last_shielded())
    ImGui::TextColored(kShieldColor, "shield: a policy's action would have closed a way home");
  if (!ImGui::BeginTable("##fleet", 5, ImGuiTableFlags_SizingStretchProp | ImGuiTableFlags_RowBg)) return;
  ImGui::TableSetupColumn("UAV", ImGuiTableColumnFlags_WidthFixed);
  ImGui::TableSetupColumn("cell", ImGuiTableColumnFlags_WidthFixed);
  ImGui::TableSetupColumn("battery", ImGuiTableColumnFlags_WidthStretch, 1.0f);
  ImGui::TableSetupColumn("state", ImGuiTableColumnFlags_WidthFixed);
  ImGui::TableSetupColumn("last step", ImGuiTableColumnFlags_WidthStretch, 1.0f);
  ImGui::TableHeadersRow();
  const double ce = player_.field().params().CE;
  for (int u = 0; u < player_.uavs(); ++u) {
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    // The light end of its path's colours: the dark end does not read on the panel's background.
    ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(render::im(render::kUavColors[u].path_start)), "UAV %d", u);
    ImGui::TableNextColumn();
    const Cell cell = player_.cell(u);
    ImGui::Text("(%d, %d)", cell.x, cell.y);
    ImGui::TableNextColumn();
    const double battery = player_.battery(u);
    ImGui::ProgressBar(static_cast<float>(std::clamp(battery / ce, 0.0, 1.0)), ImVec2(-1, 0),
                       fmt::format("{:.0f}%", 100 * std::max(0.0, battery) / ce).c_str());
    ImGui::TableNextColumn();
    switch (player_.end(u)) {
      case EpisodeEnd::Running: ImGui::TextUnformatted("flying"); break;
      case EpisodeEnd::Landed: ImGui::TextUnformatted("landed"); break;
      case EpisodeEnd::StepCap: ImGui::TextUnformatted("step cap"); break;
      case EpisodeEnd::BatteryExhausted:
      case EpisodeEnd::Collision: ImGui::TextColored(ImVec4(0.95f, 0.35f, 0.3f, 1), "lost"); break;
    }
    ImGui::TableNextColumn();
    if (const StepResult* r = player_.last_result(u)) {
      const std::optional<Action> a = player_.last_action(u);
      ImGui::TextUnformatted(fmt::format("{} {:+.3f}", a ? action_word(*a) : "-", r->reward).c_str());
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s, energy %.3f", event_name(r->event), r->energy);
    } else {
      ImGui::TextDisabled(player_.step() == 0 ? "on the base" : "done");
    }
  }
  ImGui::EndTable();
}

void Lab::draw_player_panel() {
  if (!ImGui::CollapsingHeader("Episode", ImGuiTreeNodeFlags_DefaultOpen)) return;
  if (player_.empty()) {
    ImGui::TextDisabled("Train a planner, run the oracle or open a trajectory file.");
    return;
  }
  ImGui::TextWrapped("%s", player_.source().c_str());
  const ImVec2 small(2.6f * ImGui::GetFontSize(), 0);
  command_button("to_start", small);
  ImGui::SameLine();
  command_button("step_back", small);
  ImGui::SameLine();
  command_button("play", ImVec2(4.5f * ImGui::GetFontSize(), 0), player_.playing() ? "Pause" : "Play");
  ImGui::SameLine();
  command_button("step_forward", small);
  ImGui::SameLine();
  command_button("to_end", small);

  int step = player_.step();
  ImGui::SetNextItemWidth(-1);
  if (ImGui::SliderInt("##scrub", &step, 0, player_.steps(), "step %d")) drive_player().seek(step);
  draw_shielded_marks(shielded_of(player_.episode()), player_.steps());
  float speed = static_cast<float>(player_.speed());
  ImGui::SetNextItemWidth(-5 * ImGui::GetFontSize());
  if (ImGui::SliderFloat("speed", &speed, 0.25f, 240.0f, "%.2g steps/s", ImGuiSliderFlags_Logarithmic)) {
    drive_player().set_speed(speed);
  }

  ImGui::Separator();
  const Metrics m = player_.metrics_so_far();
  if (player_.uavs() > 1) {
    draw_fleet_rows();
  } else {
    draw_lone_uav_rows();
  }

  if (ImGui::BeginTable("##metrics", 4, ImGuiTableFlags_SizingStretchSame)) {
    const auto cell_text = [](const char* label, std::string value) {
      ImGui::TableNextColumn();
      ImGui::TextDisabled("%s", label);
      ImGui::TextUnformatted(value.c_str());
    };
    cell_text("CR", fmt::format("{:.3f}", m.coverage));
    cell_text("SR", fmt::format("{:.3f}", m.safety));
    cell_text("EC", fmt::format("{:.3f}", m.energy));
    cell_text("reward", fmt::format("{:.2f}", m.reward));
    cell_text("r_end", fmt::format("{:.2f}", m.reward_parts.end));
    cell_text("r_poi", fmt::format("{:.2f}", m.reward_parts.poi));
    cell_text("r_col", fmt::format("{:.2f}", m.reward_parts.col));
    cell_text("r_pow", fmt::format("{:.3f}", m.reward_parts.pow));
    ImGui::EndTable();
  }
  ImGui::Text("collisions %d   %s", m.collisions,
              m.returned ? (player_.uavs() > 1 ? "all landed on the base" : "landed on the base") : "not home");
  if (player_.field().dynamic()) {
    const EpisodeState& s = player_.state();
    ImGui::Text("lost to the fire so far %d of %d   fire tick %d", s.lost_count, player_.field().poi_count(), s.tick);
  }

  const char* overlays[] = {"no overlay", "greedy actions", "value heat"};
  int mode = static_cast<int>(overlay_mode_);
  ImGui::SetNextItemWidth(-1);
  if (ImGui::Combo("##overlay", &mode, overlays, 3)) overlay_mode_ = static_cast<OverlayMode>(mode);
  if (ImGui::IsItemHovered()) {
    ImGui::SetTooltip("What the trained planner would do, or how it values each cell, with the PoIs visited so far");
  }
  draw_forecast_controls();
}

void Lab::draw_compare_panel() {
  if (!ImGui::CollapsingHeader("Compare", ImGuiTreeNodeFlags_DefaultOpen)) return;
  const std::span<const RunResult> runs = training_.comparison().results();
  if (runs.empty()) {
    ImGui::TextDisabled("Each finished training on this field adds a row.");
    return;
  }
  const ImGuiTableFlags flags = ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerH | ImGuiTableFlags_SizingFixedFit;
  if (ImGui::BeginTable("##compare", 7, flags)) {
    ImGui::TableSetupColumn("planner", ImGuiTableColumnFlags_WidthStretch);
    ImGui::TableSetupColumn("CR");
    ImGui::TableSetupColumn("SR");
    ImGui::TableSetupColumn("EC");
    ImGui::TableSetupColumn("steps");
    ImGui::TableSetupColumn("return");
    ImGui::TableSetupColumn("time");
    ImGui::TableHeadersRow();
    for (std::size_t i = 0; i < runs.size(); ++i) {
      const RunResult& r = runs[i];
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      const bool ceiling = document_.scenario().dynamics && r.planner == "oracle" && r.preset == "best";
      const std::string label = ceiling ? fmt::format("clairvoyant ceiling ({} {})##run{}", r.planner, r.preset, i)
                                        : fmt::format("{} ({})##run{}", r.planner, r.preset, i);
      if (ImGui::Selectable(label.c_str(), player_.source() == fmt::format("{} ({})", r.planner, r.preset),
                            ImGuiSelectableFlags_SpanAllColumns)) {
        show_run(i);
      }
      if (ImGui::IsItemHovered()) {
        ImGui::SetTooltip("%d episodes, seed %llu; click to play its episode", r.episodes,
                          static_cast<unsigned long long>(r.seed));
      }
      ImGui::TableNextColumn();
      ImGui::Text("%.2f", metrics_of(r.episode).coverage);
      ImGui::TableNextColumn();
      ImGui::Text("%.2f", metrics_of(r.episode).safety);
      ImGui::TableNextColumn();
      ImGui::Text("%.2f", metrics_of(r.episode).energy);
      ImGui::TableNextColumn();
      ImGui::Text("%d", metrics_of(r.episode).steps);
      ImGui::TableNextColumn();
      ImGui::Text(r.planner == "oracle" ? "%.2f*" : "%.2f", metrics_of(r.episode).reward);
      if (r.planner == "oracle" && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", kOracleObjective.data());
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(duration_text(r.train_seconds).c_str());
    }
    ImGui::EndTable();
  }
  if (std::any_of(runs.begin(), runs.end(), [](const RunResult& r) { return r.planner == "oracle"; }))
    ImGui::TextDisabled("* %s", kOracleObjective.data());
  if (ImGui::SmallButton("Clear")) training_.clear_comparison();
}

}  // namespace farlab::app
