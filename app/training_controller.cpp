#include "app/training_controller.h"

#include <fmt/format.h>

#include <stdexcept>

#include "planners/planner_file.h"

namespace farlab::app {

void show_flight(EpisodePlayer& player, std::shared_ptr<const Field> field, FlownEpisode episode, std::string source) {
  player.load(std::move(field), std::move(episode), std::move(source));
  player.to_end();
}

TrainingController::TrainingController(const PlannerRegistry& registry) : registry_(&registry), session_(registry) {}

std::optional<std::string> TrainingController::start(std::shared_ptr<const Field> field,
                                                     const TrainingRequest& request) {
  if (!field) return "the field is not valid";
  try {
    session_.start(std::move(field), request);
  } catch (const std::exception& e) {
    return e.what();
  }
  reported_ = false;
  follow_live_ = true;
  curves_.reset({});
  snapshot_ = {};
  inspection_.reset();
  return std::nullopt;
}

std::optional<std::string> TrainingController::start_all(std::shared_ptr<const Field> field, std::uint64_t seed,
                                                         double seconds) {
  queue_.clear();
  for (const PlannerInfo& info : registry_->all()) {
    TrainingRequest request;
    request.planner = info.name;
    request.seed = seed;
    request.budget.seconds = seconds;
    queue_.push(std::move(request));
  }
  return start_next_queued(field);
}

std::optional<std::string> TrainingController::start_next_queued(const std::shared_ptr<const Field>& field) {
  std::optional<std::string> problem;
  while (std::optional<TrainingRequest> request = queue_.next()) {
    problem = start(field, *request);
    if (!problem) return std::nullopt;
  }
  return problem;
}

void TrainingController::stop() {
  queue_.clear();
  session_.stop();
}

bool TrainingController::running() const {
  const TrainingState state = session_.state();
  return state == TrainingState::Training || state == TrainingState::Paused;
}

bool TrainingController::trained_on(const std::shared_ptr<const Field>& field) const {
  return field && session_.field() == field;
}

bool TrainingController::has_planner_to_save(const std::shared_ptr<const Field>& field) const {
  const TrainingState state = session_.state();
  return trained_on(field) &&
         (state == TrainingState::Finished || state == TrainingState::Stopped || state == TrainingState::Paused);
}

std::string TrainingController::planner_file_text() {
  std::string text;
  if (!session_.with_planner([&](const Planner& p) { text = farlab::planner_file_text(p); })) {
    throw std::logic_error("no trained planner to save while it trains");
  }
  return text;
}

void TrainingController::field_changed() {
  comparison_.clear();
  queue_.clear();
}

TrainingNews TrainingController::update(const std::shared_ptr<const Field>& field, EpisodePlayer& player) {
  TrainingNews news;
  TrainingSnapshot snapshot = session_.take_snapshot();
  if (snapshot.inspection) inspection_ = std::move(snapshot.inspection);
  if (!snapshot.new_records.empty()) {
    // The planner's own columns are known once it runs: the table takes them with its first rows.
    if (curves_.rows() == 0) curves_.reset(snapshot.extra_columns);
    curves_.append(snapshot.new_records);
    snapshot.new_records.clear();
    news.curves_grew = true;
  }
  const TrainingRequest& request = session_.request();
  // The snapshot's own field: the session may have gone on with an edited one since.
  const bool ours = field && snapshot.field == field;
  if (snapshot.field_change) {
    news.message = fmt::format("{} goes on with the edited field after {} episodes: {}", request.planner,
                               snapshot.field_change->episode, snapshot.field_change->carried);
  }
  if (snapshot.greedy && running() && follow_live_ && ours) {
    show_flight(player, field, std::move(*snapshot.greedy),
                fmt::format("{} ({}) after {} episodes", request.planner, request.preset, snapshot.episode));
  }
  snapshot_ = std::move(snapshot);

  const TrainingState state = snapshot_.state;
  if ((state == TrainingState::Finished || state == TrainingState::Stopped) && !reported_ && ours) {
    reported_ = true;
    // Training has ended, so the planner is lent at once.
    session_.with_planner([&](const Planner& planner) {
      RunResult run = measure_run(planner, request, snapshot_.episode, snapshot_.seconds);
      show_flight(player, field, run.episode, fmt::format("{} ({})", run.planner, run.preset));
      const Metrics& m = metrics_of(run.episode);
      news.message = fmt::format("{} ({}): CR {:.2f}  SR {:.2f}  EC {:.2f}  after {} episodes in {:.1f} s", run.planner,
                                 run.preset, m.coverage, m.safety, m.energy, run.episodes, run.train_seconds);
      comparison_.add(std::move(run));
    });
    news.ended = true;
    if (std::optional<std::string> problem = start_next_queued(field)) {
      news.message = *problem;
      news.error = true;
    }
  } else if (state == TrainingState::Failed && !reported_) {
    reported_ = true;
    news.message = "training failed: " + snapshot_.error;
    news.error = true;
    queue_.clear();
  }
  return news;
}

}  // namespace farlab::app
