#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <optional>
#include <stop_token>
#include <thread>
#include <utility>

namespace farlab::app {

// A computation the window asks for often and may not wait on (a forecast, a field's exact
// front): a thread of its own computes the newest ask, and the last answer stays shown until a
// newer one comes. Asks made while the worker is busy replace each other, so scrubbing or
// painting costs one computation at a time. Ask needs ==, to tell a repeat; `compute` may
// answer none (nothing to show for that ask).
template <class Ask, class Result>
class BackgroundJob {
 public:
  using Compute = std::function<std::optional<Result>(const Ask&)>;

  explicit BackgroundJob(Compute compute)
      : compute_(std::move(compute)), worker_([this](std::stop_token stop) { work(stop); }) {}
  BackgroundJob(const BackgroundJob&) = delete;
  BackgroundJob& operator=(const BackgroundJob&) = delete;

  // Asks for `ask`'s answer; nothing new when it is the ask before.
  void request(Ask ask) {
    if (last_ && *last_ == ask) return;
    last_ = std::move(ask);
    {
      const std::lock_guard lock(mutex_);
      job_ = Numbered{*last_, ++asked_};
    }
    changed_.notify_all();
  }

  // Takes the worker's answer into shown(), if it is newer than that; true when it was.
  bool update() {
    std::optional<Answer> answer;
    {
      const std::lock_guard lock(mutex_);
      answer = std::exchange(answer_, std::nullopt);
    }
    if (!answer || answer->ask.number <= shown_number_) return false;
    shown_number_ = answer->ask.number;
    shown_ = std::move(answer->result);
    shown_ask_ = std::move(answer->ask.ask);
    seconds_ = answer->seconds;
    return true;
  }

  // Forgets the asks and the answer shown (what they were of changed, or the view went off).
  void clear() {
    last_.reset();
    shown_.reset();
    shown_ask_.reset();
    shown_number_ = asked_;
    seconds_ = 0;
    const std::lock_guard lock(mutex_);
    job_.reset();
  }

  // The answer to the newest ask answered since the last clear(); null before any, or when
  // that ask had none.
  const Result* shown() const { return shown_ ? &*shown_ : nullptr; }
  // The ask shown() answers. Precondition: an answer was taken since the last clear().
  const Ask& shown_ask() const { return *shown_ask_; }
  // Whether the newest ask's answer is still to come: the window keeps drawing until it is.
  bool pending() const { return asked_ > shown_number_; }
  // The wall time the shown answer took.
  double seconds() const { return seconds_; }
  // Blocks until the worker has answered the newest ask (update() still takes the answer).
  void wait() {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return answered_ >= asked_ || asked_ <= shown_number_; });
  }

 private:
  struct Numbered {
    Ask ask;
    std::uint64_t number = 0;  // counts asks since construction
  };
  struct Answer {
    Numbered ask;
    std::optional<Result> result;
    double seconds = 0;
  };

  void work(std::stop_token stop) {
    std::unique_lock lock(mutex_);
    while (changed_.wait(lock, stop, [&] { return job_.has_value(); })) {
      Answer answer{*std::exchange(job_, std::nullopt), std::nullopt, 0};
      lock.unlock();
      const auto start = std::chrono::steady_clock::now();
      answer.result = compute_(answer.ask.ask);
      answer.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      lock.lock();
      answered_ = answer.ask.number;
      answer_ = std::move(answer);
      changed_.notify_all();
    }
  }

  const Compute compute_;
  std::optional<Ask> last_;         // the newest ask, to tell a repeat (UI thread)
  std::uint64_t asked_ = 0;         // its number
  std::uint64_t shown_number_ = 0;  // the number of the ask shown_ answers, or of the last clear()
  std::optional<Result> shown_;
  std::optional<Ask> shown_ask_;
  double seconds_ = 0;

  std::mutex mutex_;
  std::condition_variable_any changed_;
  std::optional<Numbered> job_;   // an ask the worker has not taken yet
  std::optional<Answer> answer_;  // the worker's newest answer, not yet taken
  std::uint64_t answered_ = 0;    // the number of the newest ask the worker has answered
  std::jthread worker_;           // last: it starts once the rest is made, and stops first
};

}  // namespace farlab::app
