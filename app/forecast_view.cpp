#include "app/forecast_view.h"

#include <chrono>
#include <stdexcept>
#include <utility>

#include "sim/present.h"

namespace farlab::app {

namespace {

bool same_request(const ForecastRequest& a, const ForecastRequest& b) {
  return a.members == b.members && a.ticks == b.ticks && a.seed == b.seed;
}

}  // namespace

ForecastView::ForecastView() : worker_([this](std::stop_token stop) { work(stop); }) {}

void ForecastView::request(std::shared_ptr<const Field> field, const EpisodeState& state,
                           const ForecastRequest& request) {
  if (last_ && last_->field == field && last_->state == state && same_request(last_->request, request)) return;
  last_ = Ask{std::move(field), state, request, ++asked_};
  {
    const std::lock_guard lock(mutex_);
    job_ = last_;
  }
  changed_.notify_all();
}

bool ForecastView::update() {
  std::optional<Answer> answer;
  {
    const std::lock_guard lock(mutex_);
    answer = std::exchange(answer_, std::nullopt);
  }
  if (!answer || answer->ask.number <= shown_ask_) return false;
  shown_ask_ = answer->ask.number;
  shown_ = std::move(answer->chances);
  shown_from_ = std::move(answer->ask);
  seconds_ = answer->seconds;
  return true;
}

void ForecastView::clear() {
  last_.reset();
  shown_.reset();
  shown_from_ = {};
  shown_ask_ = asked_;
  seconds_ = 0;
  const std::lock_guard lock(mutex_);
  job_.reset();
}

void ForecastView::wait() {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return answered_ >= asked_ || asked_ <= shown_ask_; });
}

void ForecastView::work(std::stop_token stop) {
  std::unique_lock lock(mutex_);
  while (changed_.wait(lock, stop, [&] { return job_.has_value(); })) {
    Answer answer{*std::exchange(job_, std::nullopt), std::nullopt, 0};
    lock.unlock();
    const Ask& ask = answer.ask;
    const auto start = std::chrono::steady_clock::now();
    try {
      answer.chances = fire_chances(forecast_fire(Present(*ask.field, ask.state), ask.request));
    } catch (const std::invalid_argument&) {
      // A static field or a bad request: nothing to draw, as the window then offers none.
    }
    answer.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    lock.lock();
    answered_ = ask.number;
    answer_ = std::move(answer);
    changed_.notify_all();
  }
}

}  // namespace farlab::app
