#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/flown_episode.h"
#include "sim/cell.h"
#include "sim/episode.h"
#include "sim/episode_record.h"
#include "sim/field.h"
#include "sim/metrics.h"

namespace farlab::app {

// The step controller of the episode player (Box2D's pause/single step, MuJoCo's StepControl):
// play, pause, step, scrub and speed over one recorded episode.
class EpisodePlayer {
 public:
  static constexpr double kMinSpeed = 0.25;  // steps per second
  static constexpr double kMaxSpeed = 240;
  static constexpr double kDefaultSpeed = 4;

  // Loads an episode recorded on `field`, the lone UAV's or a fleet's; `source` says where it came from
  // ("qlearning (tuned)", a file name). Starts at step 0, paused; the speed is kept. Throws std::invalid_argument
  // if `field` is null.
  void load(std::shared_ptr<const Field> field, FlownEpisode episode, std::string source);
  // Loads the episode `actions` fly (those after it ended are dropped), recording it once.
  void load(std::shared_ptr<const Field> field, const std::vector<Action>& actions, std::string source);
  // Unloads the episode; the speed is kept.
  void clear();
  // Nothing loaded.
  bool empty() const { return field_ == nullptr; }

  // The field the episode runs on. Precondition: !empty().
  const Field& field() const { return *field_; }
  std::shared_ptr<const Field> field_ptr() const { return field_; }
  const std::string& source() const { return source_; }

  // UAVs flying the episode: 1 for the lone UAV's, the fleet's size for a fleet's.
  int uavs() const { return uav_count(record_); }
  // (Joint) steps in the episode.
  int steps() const { return steps_of(record_); }
  // Steps shown so far, 0..steps().
  int step() const { return step_; }
  // Shows the first `step` steps, clamped to 0..steps(); keeps playing if playing.
  void seek(int step);

  // Each of these pauses playback.
  void step_forward();
  void step_back();
  void to_start();
  void to_end();

  // Starts playback, from step 0 when at the end; an episode of no steps stays paused.
  void play();
  void pause() { playing_ = false; }
  void toggle_play();
  bool playing() const { return playing_; }

  // Clamped to [kMinSpeed, kMaxSpeed]; NaN is ignored.
  void set_speed(double steps_per_second);
  double speed() const { return speed_; }

  // Advances playback by wall time, carrying fractions of a step over to the next call; returns true if the
  // step changed. Pauses at the end.
  bool advance(double seconds);

  // UAV u's cell after step() steps; {0, 0} when empty.
  Cell cell(int u = 0) const;
  // UAV u's battery En_T (Eq. 6) after step() steps; 0 when empty.
  double battery(int u = 0) const;
  // How UAV u stands after step() steps: Running while it flies. Precondition: !empty().
  EpisodeEnd end(int u = 0) const;
  // The episode's state after step() steps (the PoIs visited and lost so far, the fire), as UAV 0 sees it in a
  // fleet. Precondition: !empty().
  EpisodeState state() const;
  // What UAV u did in the step that led to step(); null at step 0 and for a UAV that no longer flew then.
  const StepResult* last_result(int u = 0) const;
  // UAV u's action of that step; none when last_result(u) is null.
  std::optional<Action> last_action(int u = 0) const;
  // Whether the planner's way-home shield chose an action of that step over its policy's (SPEC section 11).
  bool last_shielded() const;
  // The metrics of the first step() steps: the full replay's metrics at the end; default metrics when empty.
  Metrics metrics_so_far() const;
  // The whole episode as recorded; an empty lone record when nothing is loaded.
  const FlownEpisode& episode() const { return record_; }

 private:
  std::shared_ptr<const Field> field_;
  std::string source_;
  FlownEpisode record_;  // the states and metrics after every step: scrubbing costs nothing
  int step_ = 0;
  bool playing_ = false;
  double speed_ = kDefaultSpeed;
  double pending_steps_ = 0;  // the fraction of a step advance() has not shown yet
};

}  // namespace farlab::app
