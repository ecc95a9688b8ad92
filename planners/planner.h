#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <stop_token>
#include <string>
#include <string_view>
#include <vector>

#include "planners/parameter_spec.h"
#include "sim/cell_overlay.h"
#include "sim/episode_record.h"
#include "sim/fleet_present.h"
#include "sim/fleet_record.h"
#include "sim/metrics.h"
#include "sim/present.h"

namespace farlab {

class TrainingRun;

// How much a planner may train; zero means "the planner's own default" for episodes and
// "no limit" for seconds. Whichever runs out first ends training.
struct TrainingBudget {
  int episodes = 0;
  double seconds = 0;
};

// One training episode, the data of the paper's Figures 2-5 (and epsilon, and what a
// planner adds: a loss, a generation's best fitness).
// A value a training record does not have (an epsilon, an extra column), written as an empty cell.
inline constexpr double kNoValue = std::numeric_limits<double>::quiet_NaN();

struct TrainingRecord {
  int episode = 0;  // from 1
  int steps = 0;
  int collisions = 0;
  double reward = 0;
  RewardParts reward_parts;
  int visited = 0;  // PoIs visited
  double epsilon = kNoValue;
  std::vector<double> extra;  // one value per Planner::extra_columns()
};

// Where training stands, handed to the progress callback after each episode.
struct TrainingProgress {
  int episode = 0;
  int total_episodes = 0;
  double seconds = 0;
  const TrainingRecord* last = nullptr;
};
using ProgressCallback = std::function<void(const TrainingProgress&)>;

// One planner of one field, made from complete values of its kind (PlannerInfo::make) and never
// reshaped after: trains, then flies greedily. Planners own their random generators, seeded at
// construction; the same seed gives the same results exactly.
class Planner {
 public:
  virtual ~Planner() = default;
  Planner(const Planner&) = delete;
  Planner& operator=(const Planner&) = delete;

  virtual std::string_view name() const = 0;
  const Field& field() const { return *field_; }
  // The values it was made with, and the preset they started from.
  const PlannerValues& values() const { return values_; }
  const std::string& preset() const { return values_.preset(); }
  // The seed it was made with: its random generators' and its forecasts' (the shield's).
  std::uint64_t seed() const { return seed_; }

  // Learns the field until the budget is spent or `stop` is requested; results so far are kept
  // and training may be resumed by calling again.
  virtual void train(const TrainingBudget& budget, const ProgressCallback& progress, std::stop_token stop) = 0;
  // The greedy (no exploration) action in the present of an episode on this field's definition,
  // on whichever realisation of its fire it flies (SPEC section 11): the present is all a
  // planner without foresight sees. The oracle's clairvoyant presets act on their own field's
  // realisation, which is their privilege.
  virtual Action act(const Present& present) const = 0;
  // The joint action of a fleet on this field's definition (SPEC section 10). By default every
  // UAV flies this planner's own policy (parameter sharing), in UAV order, each on the present
  // the UAVs before it left in the step: a PoI one takes the next sees taken.
  virtual JointAction act_fleet(const FleetPresent& present) const;
  // Whether act() reads the future of its own field's fire (the oracle's clairvoyant presets on
  // a spreading fire): its flight is a ceiling for that realisation, not a policy for others.
  virtual bool clairvoyant() const { return false; }
  // Values and greedy actions for drawing; empty vectors when the planner has none.
  virtual CellOverlay inspect(const EpisodeState& state) const = 0;

  // Everything needed to act as trained, and to continue training, as JSON.
  virtual nlohmann::json save() const = 0;
  // Restores what save() wrote; throws std::invalid_argument on data of another planner or
  // field, or saved with other values (read them first: PlannerValues::from_json).
  virtual void load(const nlohmann::json& saved) = 0;

  // Facts about the trained planner worth reporting beside its metrics (the oracle: "exact").
  virtual nlohmann::json summary() const { return nlohmann::json::object(); }

  // Names of the planner's own columns in TrainingRecord::extra.
  virtual std::vector<std::string> extra_columns() const { return {}; }
  const std::vector<TrainingRecord>& records() const { return records_; }

 protected:
  Planner(std::shared_ptr<const Field> field, PlannerValues values, std::uint64_t seed)
      : field_(std::move(field)), values_(std::move(values)), seed_(seed) {}
  // Throws std::invalid_argument unless `saved` holds this planner's name and values (save()'s
  // "planner" and "parameters").
  void check_saved(const nlohmann::json& saved) const;
  // For planners that train on nothing (they plan): `flown` as the one training record of `run`,
  // a run of one episode whatever the budget, reported to `progress`.
  void record_flight(const EpisodeRecord& flown, const TrainingRun& run, const ProgressCallback& progress);

  std::shared_ptr<const Field> field_;
  PlannerValues values_;
  std::uint64_t seed_;
  std::vector<TrainingRecord> records_;
};

// The planner's greedy episode from the start, recorded; the battery bounds its length. Every
// greedy flight flies through the planner's way-home shield (planners/way_home_shield.h), and
// the record names the steps where the shield overrode the policy.
EpisodeRecord greedy_episode(const Planner& planner);
// Its actions.
std::vector<Action> greedy_actions(const Planner& planner);
// Its greedy episode flown closed-loop on `world`, another realisation of its field's fire.
EpisodeRecord greedy_episode(const Planner& planner, const Field& world);

// The planner's greedy fleet episode (SPEC section 10) flown closed-loop on `world`, its field or
// another realisation of its fire, each UAV's action through the way-home shield; the record
// names the joint steps where the shield overrode a UAV's.
FleetRecord greedy_fleet_episode(const Planner& planner, const Field& world);
inline FleetRecord greedy_fleet_episode(const Planner& planner) { return greedy_fleet_episode(planner, planner.field()); }

// The inspection of a planner that knows actions but no values (routes, flights): per free cell
// the action `act` takes with the UAV moved there and the same PoIs visited; values all NaN.
CellOverlay inspect_actions(const Field& field, const EpisodeState& state,
                            const std::function<Action(const EpisodeState&)>& act);

}  // namespace farlab
