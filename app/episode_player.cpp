#include "app/episode_player.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace farlab::app {

void EpisodePlayer::load(std::shared_ptr<const Field> field, std::vector<Action> actions, std::string source) {
  if (!field) throw std::invalid_argument("EpisodePlayer::load: no field");
  Replay replayed = farlab::replay(*field, actions);
  actions.resize(replayed.steps_taken());

  // The replay keeps only the final state; scrubbing needs the state and metrics after every step.
  std::vector<EpisodeState> states;
  std::vector<Metrics> metrics;
  states.reserve(actions.size() + 1);
  metrics.reserve(actions.size() + 1);
  EpisodeState state = start_episode(*field);
  MetricsTracker tracker(*field);
  states.push_back(state);
  metrics.push_back(tracker.metrics(state));
  for (Action a : actions) {
    tracker.record(state, farlab::step(*field, state, a));
    states.push_back(state);
    metrics.push_back(tracker.metrics(state));
  }

  field_ = std::move(field);
  actions_ = std::move(actions);
  source_ = std::move(source);
  replay_ = std::move(replayed);
  states_ = std::move(states);
  metrics_ = std::move(metrics);
  step_ = 0;
  playing_ = false;
  pending_steps_ = 0;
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

Cell EpisodePlayer::cell() const { return empty() ? Cell{} : replay_.cells[step_]; }

double EpisodePlayer::battery() const { return empty() ? 0.0 : states_[step_].battery; }

const StepResult* EpisodePlayer::last_result() const { return step_ > 0 ? &replay_.results[step_ - 1] : nullptr; }

std::optional<Action> EpisodePlayer::last_action() const {
  if (step_ == 0) return std::nullopt;
  return actions_[step_ - 1];
}

Metrics EpisodePlayer::metrics_so_far() const { return empty() ? Metrics{} : metrics_[step_]; }

}  // namespace farlab::app
