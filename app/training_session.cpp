#include "app/training_session.h"

#include <sys/resource.h>
#include <unistd.h>

#include <exception>
#include <stdexcept>

namespace farlab::app {

namespace {

// Training takes a whole core for as long as it runs; at a lower priority than the window's
// thread (and a software GL driver's), the window keeps drawing on time on a machine with few
// cores. Only this thread is lowered; where that fails nothing else changes.
void yield_to_the_window() { setpriority(PRIO_PROCESS, static_cast<id_t>(gettid()), 10); }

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
  }
  planner_ = std::move(planner);
  field_ = std::move(field);
  request_ = std::move(started);
  last_greedy_ = {};
  rate_episode_ = 0;
  rate_seconds_ = 0;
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
  s.new_records = std::exchange(pending_, {});
  s.extra_columns = extra_columns_;
  s.episode = episode_;
  s.total_episodes = total_episodes_;
  s.seconds = watch_.seconds();
  s.episodes_per_second = episodes_per_second_;
  s.greedy = std::exchange(greedy_, std::nullopt);
  s.error = error_;
  s.inspection = std::exchange(inspection_, std::nullopt);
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

std::shared_ptr<const Field> TrainingSession::field() const { return field_; }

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
    planner_->train(
        budget, [&](const TrainingProgress& p) { on_episode(p, stop); }, stop);
    bool cut_short;
    {
      std::lock_guard lock(mutex_);
      cut_short = stop.stop_requested() && (total_episodes_ == 0 || episode_ < total_episodes_);
    }
    // The trained planner's flight, however recently the last one was flown.
    EpisodeRecord greedy = greedy_episode(*planner_);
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

void TrainingSession::on_episode(const TrainingProgress& progress, const std::stop_token& stop) {
  // Flown outside the lock (the planner is this thread's until it parks), and seldom: Q-learning's episodes take
  // microseconds, a greedy flight about as long.
  const Clock::time_point now = Clock::now();
  const bool refresh = now - last_greedy_ >= kGreedyInterval;
  std::optional<EpisodeRecord> greedy;
  if (refresh) {
    greedy = greedy_episode(*planner_);
    last_greedy_ = now;
  }

  std::unique_lock lock(mutex_);
  if (progress.last) pending_.push_back(*progress.last);
  episode_ = progress.episode;
  total_episodes_ = progress.total_episodes;
  if (refresh) {
    greedy_ = std::move(greedy);
    const double seconds = watch_.seconds();
    if (seconds > rate_seconds_) episodes_per_second_ = (episode_ - rate_episode_) / (seconds - rate_seconds_);
    rate_episode_ = episode_;
    rate_seconds_ = seconds;
  }

  answer_inspection(lock);
  const auto may_go_on = [&] { return borrowers_ == 0 && (!pause_requested_ || stop.stop_requested()); };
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
  if (state_ == TrainingState::Paused) {
    state_ = TrainingState::Training;
    watch_.run();
  }
}

}  // namespace farlab::app
