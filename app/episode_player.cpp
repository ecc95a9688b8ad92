#include "app/episode_player.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace farlab::app {

void EpisodePlayer::load(std::shared_ptr<const Field> field, FlownEpisode episode, std::string source) {
  if (!field) throw std::invalid_argument("EpisodePlayer::load: no field");
  field_ = std::move(field);
  record_ = std::move(episode);
  source_ = std::move(source);
  step_ = 0;
  playing_ = false;
  pending_steps_ = 0;
}

void EpisodePlayer::load(std::shared_ptr<const Field> field, const std::vector<Action>& actions, std::string source) {
  if (!field) throw std::invalid_argument("EpisodePlayer::load: no field");
  EpisodeRecord episode = farlab::replay(*field, actions);
  load(std::move(field), std::move(episode), std::move(source));
}

void EpisodePlayer::clear() {
  const double speed = speed_;
  *this = EpisodePlayer();
  speed_ = speed;
}

void EpisodePlayer::seek(int step) {
  step_ = std::clamp(step, 0, steps());
  pending_steps_ = 0;
}

void EpisodePlayer::step_forward() {
  pause();
  seek(step_ + 1);
}

void EpisodePlayer::step_back() {
  pause();
  seek(step_ - 1);
}

void EpisodePlayer::to_start() {
  pause();
  seek(0);
}

void EpisodePlayer::to_end() {
  pause();
  seek(steps());
}

void EpisodePlayer::play() {
  if (steps() == 0) return;
  if (step_ == steps()) seek(0);
  playing_ = true;
  pending_steps_ = 0;
}

void EpisodePlayer::toggle_play() {
  if (playing_)
    pause();
  else
    play();
}

void EpisodePlayer::set_speed(double steps_per_second) {
  if (std::isnan(steps_per_second)) return;
  speed_ = std::clamp(steps_per_second, kMinSpeed, kMaxSpeed);
}

bool EpisodePlayer::advance(double seconds) {
  if (!playing_) return false;
  if (step_ >= steps()) {  // a seek to the end while playing
    pause();
    return false;
  }
  // Negative or NaN time (a clock stepped back) shows nothing rather than rewinding.
  if (!(seconds > 0)) return false;
  pending_steps_ += seconds * speed_;
  const double whole = std::floor(pending_steps_);
  if (whole < 1) return false;
  const int remaining = steps() - step_;
  if (whole >= remaining) {
    step_ = steps();
    pause();
    pending_steps_ = 0;
  } else {
    step_ += static_cast<int>(whole);
    pending_steps_ -= whole;
  }
  return true;
}

Cell EpisodePlayer::cell(int u) const {
  if (empty()) return {};
  if (const auto* fleet = std::get_if<FleetRecord>(&record_)) return field_->cell(fleet->states[step_].uav(u).cell);
  return std::get<EpisodeRecord>(record_).cells[step_];
}

double EpisodePlayer::battery(int u) const {
  if (empty()) return 0.0;
  if (const auto* fleet = std::get_if<FleetRecord>(&record_)) return fleet->states[step_].uav(u).battery;
  return std::get<EpisodeRecord>(record_).states[step_].battery;
}

EpisodeEnd EpisodePlayer::end(int u) const {
  if (const auto* fleet = std::get_if<FleetRecord>(&record_)) return fleet->states[step_].uav(u).end;
  return std::get<EpisodeRecord>(record_).states[step_].end;
}

EpisodeState EpisodePlayer::state() const {
  if (const auto* fleet = std::get_if<FleetRecord>(&record_)) return fleet->states[step_].view(0);
  return std::get<EpisodeRecord>(record_).states[step_];
}

const StepResult* EpisodePlayer::last_result(int u) const {
  if (step_ == 0) return nullptr;
  if (const auto* fleet = std::get_if<FleetRecord>(&record_)) {
    const FleetStepResult& r = fleet->results[step_ - 1];
    return r.took_step(u) ? &r.uavs[u] : nullptr;
  }
  return &std::get<EpisodeRecord>(record_).results[step_ - 1];
}

std::optional<Action> EpisodePlayer::last_action(int u) const {
  if (!last_result(u)) return std::nullopt;
  if (const auto* fleet = std::get_if<FleetRecord>(&record_)) return fleet->actions[step_ - 1][u];
  return std::get<EpisodeRecord>(record_).actions[step_ - 1];
}

bool EpisodePlayer::last_shielded() const {
  const std::vector<int>& shielded = shielded_of(record_);
  return step_ > 0 && std::binary_search(shielded.begin(), shielded.end(), step_);
}

Metrics EpisodePlayer::metrics_so_far() const {
  if (empty()) return Metrics{};
  if (const auto* fleet = std::get_if<FleetRecord>(&record_)) return fleet->metrics_after[step_].fleet;
  return std::get<EpisodeRecord>(record_).metrics_after[step_];
}

}  // namespace farlab::app
