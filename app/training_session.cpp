#include "app/training_session.h"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <exception>
#include <stdexcept>

#include <fmt/format.h>

namespace farlab::app {

namespace {

// Training takes a whole core for as long as it runs; at a lower priority than the window's
// thread (and a software GL driver's), the window keeps drawing on time on a machine with few
// cores. Only this thread is lowered; where that fails nothing else changes.
void yield_to_the_window() { setpriority(PRIO_PROCESS, static_cast<id_t>(gettid()), 10); }

// Why what a planner learned on `from` means nothing on `to`, whatever its load() would take: a
// state's cell and visited PoIs are numbered on the field, so the size and the PoIs must be the same.
std::optional<std::string> why_not_carried(const Field& from, const Field& to) {
  if (from.width() != to.width() || from.height() != to.height()) return "the field's size changed";
  const auto same_cell = [](const Poi& a, const Poi& b) { return a.cell == b.cell; };
  if (!std::ranges::equal(from.pois(), to.pois(), same_cell)) return "the PoIs changed";
  return std::nullopt;
}

}  // namespace

std::string_view to_string(TrainingState state) {
  switch (state) {
    case TrainingState::Idle: return "idle";
    case TrainingState::Training: return "training";
    case TrainingState::Paused: return "paused";
    case TrainingState::Finished: return "finished";
    case TrainingState::Stopped: return "stopped";
    case TrainingState::Failed: return "failed";
  }
  return "unknown";
}

void TrainingSession::Stopwatch::halt() {
  if (since) total += Clock::now() - *since;
  since.reset();
}

double TrainingSession::Stopwatch::seconds() const {
  const Clock::duration running = since ? Clock::now() - *since : Clock::duration{};
  return std::chrono::duration<double>(total + running).count();
}

TrainingSession::TrainingSession(const PlannerRegistry& registry) : registry_(&registry) {}

TrainingSession::~TrainingSession() { discard(); }

void TrainingSession::start(std::shared_ptr<const Field> field, const TrainingRequest& request) {
  if (!field) throw std::invalid_argument("training needs a field");
  // Everything that can reject the request comes before the running session is touched.
  PlannerValues values = registry_->at(request.planner).values(request.preset);
  for (const auto& [name, value] : request.parameters) values.set(name, value);
  std::unique_ptr<Planner> planner = registry_->make(field, values, request.seed);
  TrainingRequest started = request;
  started.preset = planner->preset();

  discard();
  {
    std::lock_guard lock(mutex_);
    field_ = std::move(field);
    state_ = TrainingState::Training;
    running_ = true;
    parked_ = false;
    pause_requested_ = false;
    pending_.clear();
    extra_columns_ = planner->extra_columns();
    episode_ = total_episodes_ = 0;
    episodes_per_second_ = 0;
    watch_ = {};
    watch_.run();
    greedy_.reset();
    error_.clear();
    inspect_at_.reset();
    inspection_.reset();
    next_field_.reset();
    field_change_.reset();
  }
  planner_ = std::move(planner);
  request_ = std::move(started);
  last_greedy_ = {};
  rate_episode_ = 0;
  rate_seconds_ = 0;
  episode_offset_ = 0;
  episodes_before_.reset();
  thread_ = std::jthread([this](std::stop_token stop, TrainingBudget budget) { train(stop, budget); }, request_.budget);
}

void TrainingSession::discard() {
  if (!thread_.joinable()) return;
  stop();
  thread_.join();
}

void TrainingSession::pause() {
  std::lock_guard lock(mutex_);
  if (running_) pause_requested_ = true;
}

void TrainingSession::resume() {
  {
    std::lock_guard lock(mutex_);
    if (!pause_requested_) return;
    pause_requested_ = false;
    // Said at once, so the UI does not show Paused until the training thread is scheduled.
    if (state_ == TrainingState::Paused) {
      state_ = TrainingState::Training;
      watch_.run();
    }
  }
  changed_.notify_all();
}

void TrainingSession::stop() {
  if (!thread_.joinable()) return;
  thread_.request_stop();
  // The training thread checks the stop token under the lock before it waits: taking the lock after the request
  // makes sure it is either past that check or already waiting for this notification.
  { std::lock_guard lock(mutex_); }
  changed_.notify_all();
}

TrainingState TrainingSession::state() const {
  std::lock_guard lock(mutex_);
  return state_;
}

TrainingSnapshot TrainingSession::take_snapshot() {
  std::unique_lock lock(mutex_);
  // Training has ended: nothing changes the planner any more, so this thread answers.
  if (planner_ && !running_) answer_inspection(lock);
  TrainingSnapshot s;
  s.state = state_;
  s.field = field_;
  s.new_records = std::exchange(pending_, {});
  s.extra_columns = extra_columns_;
  s.episode = episode_;
  s.total_episodes = total_episodes_;
  s.seconds = watch_.seconds();
  s.episodes_per_second = episodes_per_second_;
  s.greedy = std::exchange(greedy_, std::nullopt);
  s.error = error_;
  s.inspection = std::exchange(inspection_, std::nullopt);
  s.field_change = std::exchange(field_change_, std::nullopt);
  return s;
}

void TrainingSession::request_inspection(const EpisodeState& at) {
  {
    std::lock_guard lock(mutex_);
    if (!planner_) return;
    inspect_at_ = at;
  }
  changed_.notify_all();  // a paused training thread answers at once
}

void TrainingSession::answer_inspection(std::unique_lock<std::mutex>& lock) {
  if (!inspect_at_) return;
  const EpisodeState at = *std::exchange(inspect_at_, std::nullopt);
  // Outside the lock: a network's inspection of every cell must not hold up the UI's snapshot.
  lock.unlock();
  CellOverlay inspection = planner_->inspect(at);
  lock.lock();
  inspection_.emplace(at, std::move(inspection));
}

bool TrainingSession::with_planner(const std::function<void(const Planner&)>& fn) {
  {
    std::lock_guard lock(mutex_);
    if (!planner_ || (running_ && !parked_)) return false;
    ++borrowers_;
  }
  // Given back even if fn throws, or a parked training would wait for it forever.
  struct GiveBack {
    TrainingSession* session;
    ~GiveBack() {
      {
        std::lock_guard relock(session->mutex_);
        --session->borrowers_;
      }
      session->changed_.notify_all();
    }
  } give_back{this};
  fn(*planner_);
  return true;
}

void TrainingSession::continue_on(std::shared_ptr<const Field> field) {
  {
    std::lock_guard lock(mutex_);
    if (!running_ || !field) return;
    next_field_ = std::move(field);
  }
  changed_.notify_all();  // a paused training thread goes on with it at once
}

std::shared_ptr<const Field> TrainingSession::field() const {
  std::lock_guard lock(mutex_);
  return field_;
}

const TrainingRequest& TrainingSession::request() const { return request_; }

double TrainingSession::wall_seconds() const {
  std::lock_guard lock(mutex_);
  return watch_.seconds();
}

void TrainingSession::train(std::stop_token stop, TrainingBudget budget) {
  yield_to_the_window();
  TrainingState end = TrainingState::Finished;
  std::string error;
  try {
    do {
      // Stopped by stop() or, at an episode boundary, for a field to go on with.
      std::stop_source planner_stop;
      const std::stop_callback forward(stop, [&planner_stop] { planner_stop.request_stop(); });
      planner_->train(
          budget, [&](const TrainingProgress& p) { on_episode(p, stop, planner_stop); }, planner_stop.get_token());
    } while (go_on_edited(stop, budget));
    bool cut_short;
    {
      std::lock_guard lock(mutex_);
      cut_short = stop.stop_requested() && (total_episodes_ == 0 || episode_ < total_episodes_);
    }
    // The trained planner's flight, however recently the last one was flown.
    FlownEpisode greedy = greedy_flight(*planner_);
    std::lock_guard lock(mutex_);
    greedy_ = std::move(greedy);
    end = cut_short ? TrainingState::Stopped : TrainingState::Finished;
  } catch (const std::exception& e) {
    end = TrainingState::Failed;
    error = e.what();
  } catch (...) {
    end = TrainingState::Failed;
    error = "unknown exception";
  }
  {
    std::lock_guard lock(mutex_);
    state_ = end;
    error_ = std::move(error);
    running_ = false;
    pause_requested_ = false;
    watch_.halt();
  }
  changed_.notify_all();
}

void TrainingSession::on_episode(const TrainingProgress& progress, const std::stop_token& stop,
                                 std::stop_source& planner_stop) {
  // Flown outside the lock (the planner is this thread's until it parks), and seldom: Q-learning's episodes take
  // microseconds, a greedy flight about as long.
  const Clock::time_point now = Clock::now();
  const bool refresh = now - last_greedy_ >= kGreedyInterval;
  std::optional<FlownEpisode> greedy;
  if (refresh) {
    greedy = greedy_flight(*planner_);
    last_greedy_ = now;
  }

  if (episodes_before_) episode_offset_ = *std::exchange(episodes_before_, std::nullopt) - (progress.episode - 1);
  std::unique_lock lock(mutex_);
  if (progress.last) {
    pending_.push_back(*progress.last);
    pending_.back().episode += episode_offset_;
  }
  episode_ = episode_offset_ + progress.episode;
  total_episodes_ = episode_offset_ + progress.total_episodes;
  if (refresh) {
    greedy_ = std::move(greedy);
    const double seconds = watch_.seconds();
    if (seconds > rate_seconds_) episodes_per_second_ = (episode_ - rate_episode_) / (seconds - rate_seconds_);
    rate_episode_ = episode_;
    rate_seconds_ = seconds;
  }

  answer_inspection(lock);
  park(lock, stop);
  if (next_field_) planner_stop.request_stop();
}

void TrainingSession::park(std::unique_lock<std::mutex>& lock, const std::stop_token& stop) {
  const auto may_go_on = [&] { return borrowers_ == 0 && (!pause_requested_ || stop.stop_requested() || next_field_); };
  if (may_go_on()) return;
  parked_ = true;
  while (!may_go_on()) {
    if (pause_requested_ && !stop.stop_requested() && state_ == TrainingState::Training) {
      state_ = TrainingState::Paused;
      watch_.halt();
    }
    // Not while the planner is lent out: the inspection would run beside the borrower.
    if (inspect_at_ && borrowers_ == 0) {
      parked_ = false;
      answer_inspection(lock);
      parked_ = true;
      continue;
    }
    changed_.wait(lock);
  }
  parked_ = false;
  if (state_ == TrainingState::Paused && (!pause_requested_ || stop.stop_requested())) {
    state_ = TrainingState::Training;
    watch_.run();
  }
}

bool TrainingSession::go_on_edited(const std::stop_token& stop, TrainingBudget& budget) {
  std::unique_lock lock(mutex_);
  if (!next_field_ || stop.stop_requested()) return false;
  while (next_field_ && !stop.stop_requested()) {
    const double seconds_left = request_.budget.seconds - watch_.seconds();
    // The old planner's train() may have ended with its budget rather than for the field.
    if ((total_episodes_ > 0 && episode_ >= total_episodes_) || (request_.budget.seconds > 0 && seconds_left <= 0)) {
      next_field_.reset();
      return false;
    }
    budget.episodes = total_episodes_ > 0 ? total_episodes_ - episode_ : request_.budget.episodes;
    budget.seconds = request_.budget.seconds > 0 ? seconds_left : 0;
    std::shared_ptr<const Field> field = std::exchange(next_field_, nullptr);
    lock.unlock();
    switch_to(std::move(field));
    lock.lock();
    park(lock, stop);  // a paused training stays paused on the new field
  }
  return !stop.stop_requested();
}

void TrainingSession::switch_to(std::shared_ptr<const Field> field) {
  std::unique_ptr<Planner> next = registry_->make(field, planner_->values(), request_.seed);
  std::string carried = "carried over";
  if (std::optional<std::string> why = why_not_carried(planner_->field(), *field)) {
    carried = "started afresh: " + *why;
  } else {
    try {
      next->load(planner_->save());
    } catch (const std::invalid_argument& e) {
      carried = fmt::format("started afresh: {}", e.what());
      next = registry_->make(field, planner_->values(), request_.seed);  // a refused load may have left half
    }
  }
  FlownEpisode greedy = greedy_flight(*next);
  last_greedy_ = Clock::now();
  {
    std::lock_guard lock(mutex_);
    planner_.swap(next);
    field_ = std::move(field);
    episodes_before_ = episode_;
    field_change_ = FieldChange{episode_, std::move(carried)};
    greedy_ = std::move(greedy);
    // Asked of the old field's states: the UI asks again of the new field.
    inspect_at_.reset();
    inspection_.reset();
  }
  // The old planner goes outside the lock.
}

}  // namespace farlab::app
