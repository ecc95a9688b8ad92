#pragma once

// What the window's training tests share: a small field, a deadline for what the training thread
// does, and a scripted planner a test holds at a gate.

#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "planners/registry.h"
#include "planners/shield_params.h"
#include "sim/field.h"

namespace farlab::testing {

using namespace std::chrono_literals;

// 5x5: base top left, three PoIs, one fire (one PoI beside it at high risk).
inline std::shared_ptr<const Field> small_field() {
  Scenario s;
  s.name = "session";
  s.width = s.height = 5;
  s.base = {0, 0};
  s.pois = {{2, 2}, {4, 1}, {1, 4}};
  s.fires = {{3, 2}};
  return std::make_shared<const Field>(s);
}

// Polls until pred holds; false after a deadline generous enough for a loaded sanitizer build.
template <typename Pred>
inline bool eventually(Pred pred) {
  const auto deadline = std::chrono::steady_clock::now() + 60s;
  while (!pred()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(1ms);
  }
  return true;
}

// Far more episodes than any test waits for: such runs end by stop().
constexpr int kEndless = 100000000;

// A door the test opens for a planner's training thread.
struct Gate {
  std::mutex mutex;
  std::condition_variable opened;
  bool open = false;

  void let_through() {
    {
      std::lock_guard lock(mutex);
      open = true;
    }
    opened.notify_all();
  }
  void wait() {
    std::unique_lock lock(mutex);
    opened.wait(lock, [this] { return open; });
  }
};

// Trivial episodes (it always lands), waiting at `gate` before its first and throwing after `fail_after` of them;
// its load() refuses everything when `refuses_load`.
class ScriptedPlanner final : public Planner {
 public:
  ScriptedPlanner(std::shared_ptr<const Field> field, const PlannerValues& values, std::shared_ptr<Gate> gate,
                  int fail_after, bool refuses_load = false)
      : Planner(std::move(field), values, 0),
        gate_(std::move(gate)),
        fail_after_(fail_after),
        refuses_load_(refuses_load) {}

  std::string_view name() const override { return "scripted"; }
  void train(const TrainingBudget& budget, const ProgressCallback& progress, std::stop_token stop) override {
    if (gate_) gate_->wait();
    const int episodes = budget.episodes > 0 ? budget.episodes : 10;
    for (int e = 1; e <= episodes && !stop.stop_requested(); ++e) {
      if (e > fail_after_) throw std::runtime_error("scripted failure");
      TrainingRecord r;
      r.episode = static_cast<int>(records_.size()) + 1;
      records_.push_back(r);
      progress({e, episodes, 0, &records_.back()});
    }
  }
  Action act(const Present&) const override { return Action::Land; }
  // Every cell valued at the episodes trained so far; the greedy action Land on the UAV's cell.
  CellOverlay inspect(const EpisodeState& at) const override {
    CellOverlay i;
    i.value.assign(static_cast<std::size_t>(field().cell_count()), static_cast<double>(records_.size()));
    i.greedy.assign(i.value.size(), std::nullopt);
    i.greedy[static_cast<std::size_t>(at.cell)] = Action::Land;
    return i;
  }
  nlohmann::json save() const override { return {}; }
  void load(const nlohmann::json&) override {
    if (refuses_load_) throw std::invalid_argument("scripted: refuses what it saved");
  }

 private:
  std::shared_ptr<Gate> gate_;
  int fail_after_;
  bool refuses_load_;
};

// A registry entry of scripted planners: no parameters but every planner's (the shield's), one preset "only".
inline PlannerInfo scripted_planner(std::string name, std::string description, std::shared_ptr<Gate> gate,
                                    int fail_after, bool refuses_load = false) {
  return {std::move(name),
          std::move(description),
          std::make_shared<const ParameterSpecs>(shield_parameter_specs()),
          {{"only", "", {}}},
          [gate, fail_after, refuses_load](std::shared_ptr<const Field> f, const PlannerValues& v, std::uint64_t) {
            return std::make_unique<ScriptedPlanner>(std::move(f), v, gate, fail_after, refuses_load);
          }};
}

}  // namespace farlab::testing
