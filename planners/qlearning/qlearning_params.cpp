#include "planners/qlearning/qlearning_params.h"

namespace farlab {

const ParameterSchema<QLearningParams>& qlearning_parameters() {
  using P = QLearningParams;
  static const ParameterSchema<QLearningParams> schema(with_reward_weights<P>({
      {"learning_rate", "alpha of Eq. 15", &P::learning_rate, 0, 1},
      {"discount", "gamma of Eq. 15", &P::discount, 0, 1},
      {"epsilon_start", "exploration rate of the first episode (Eq. 1)", &P::epsilon_start, 0, 1},
      {"epsilon_min", "exploration rate floor (Eq. 1)", &P::epsilon_min, 0, 1},
      {"epsilon_decay", "exploration rate factor per episode (Eq. 1)", &P::epsilon_decay, 0, 1},
      {"episodes", "training episodes when no budget is given", &P::episodes, 1, 100000000},
      {"optimism", "a new state's Q starts at optimism * 2 (k + 1), landing with one PoI more than the k visited",
       &P::optimism, 0, 1e6},
      {"guide", "minus guide * steps to the nearest unvisited PoI (or home) where a new state's action leads",
       &P::guide, 0, 1e6},
      {"mask_useless", "never fly out of the field, into fire or obstacles, or L off the base", &P::mask_useless},
      {"backward_replay", "after each episode, apply Eq. 15 again from its last step to its first",
       &P::backward_replay},
      {"replay_best", "after each episode, also replay the best episode so far backwards", &P::replay_best},
      {"homing", "per training step, the chance to fly straight home and land for the rest of the episode", &P::homing,
       0, 1},
      {"fire_tick", "on a dynamic field the state holds the fire tick (SPEC section 7)", &P::fire_tick},
      {"time_bucket", "where the state holds no fire tick, k > 0: it holds steps / k, a bucket of the battery spent",
       &P::time_bucket, 0, 1000000},
      {"fresh_fire",
       "on a dynamic field each training episode flies another realisation of the fire, drawn from the planner's seed "
       "(SPEC section 11: never the one it is judged on); false: the field's own",
       &P::fresh_fire},
      {"fire_pool",
       "with fresh_fire: 0, a new realisation every episode; k, episode e flies the (e mod k)-th, compiled once",
       &P::fire_pool, 0, 1000000},
      {"polish",
       "on a static field, after training: improve the order in which the best flight visits its PoIs by local "
       "search, each candidate flown and kept only if it lands with a higher reward; the policy flies the result",
       &P::polish},
      {"polish_flights", "with polish: the most candidate flights the local search flies", &P::polish_flights, 1,
       100000000},
      {"polish_restarts", "with polish: perturbations of the best order, each searched again (iterated local search)",
       &P::polish_restarts, 0, 1000000},
  }));
  return schema;
}

std::vector<PlannerPreset> qlearning_presets() {
  // tuned: measured on the Table IV rows against the oracle (docs/planners.md): a deterministic
  // field wants alpha = 1; gamma near 1 values coverage over the discount; the rest steers
  // exploration, which Q-learning, being off-policy, may do any way it likes. tuned-no-polish is
  // tuned without the search, so that a table can set what was learnt beside it.
  const std::vector<std::pair<std::string, ParameterValue>> learning = {
      {"learning_rate", 1.0},    {"discount", 0.999}, {"epsilon_min", 0.01}, {"epsilon_decay", 0.99997},
      {"episodes", 500000},      {"optimism", 1.0},   {"guide", 0.1},        {"mask_useless", true},
      {"backward_replay", true}, {"homing", 0.01},    {"replay_best", true}};
  auto tuned = learning;
  tuned.insert(tuned.end(), {{"polish", true}, {"polish_restarts", 30}});
  return {{"tuned",
           "adds to Eq. 15 alpha 1 and gamma 0.999, action masks (mask_useless), optimistic and map-guided "
           "initial Q values, backward and best-episode replay, homing flights in training, and after training a "
           "search, not learning: an iterated local search over the route (polish) whose flight act replays; off it "
           "(a fleet's UAV, another fire) act resumes it where it can, else flies to the nearest waiting PoI on a "
           "static field and by the table on spreading fire",
           tuned},
          {"tuned-no-polish",
           "tuned without the route search: every action act takes comes from the Q-table, learnt with tuned's "
           "masks, initial values, replays and homing flights",
           learning},
          {"paper", "Table III as printed, nothing added: no masks, Q starts at 0, the table's greedy flight", {}}};
}

}  // namespace farlab
