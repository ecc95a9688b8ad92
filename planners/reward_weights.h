#pragma once

#include <vector>

#include "planners/parameter_schema.h"
#include "sim/episode.h"

namespace farlab {

// The weights of the reward a learner learns from (issue 26): each multiplies its part of the
// paper's reward, so 1 everywhere is the paper's reward bit for bit. The environment's return and
// metrics stay Eqs. 10-14 whatever the weights; only what the learner learns from (and the flights
// it compares while it learns) is reweighed. A learner's Params derives from it, and its schema
// ends with reward_weight_bindings().
struct RewardWeights {
  double weight_hr = 1;         // multiplies Eq. 13's 2 N_LR of an HR visit
  double weight_mr = 1;         // multiplies Eq. 13's N_LR of an MR visit
  double weight_lr = 1;         // multiplies Eq. 13's 0.5 of an LR visit
  double weight_collision = 1;  // multiplies Eq. 12's -G / M^2
  double weight_step = 1;       // multiplies Eq. 14's -0.15 / M^2 of a step that neither visits nor lands

  // The weight of a visit to a PoI of class `risk`.
  double visit(Risk risk) const {
    switch (risk) {
      case Risk::High: return weight_hr;
      case Risk::Moderate: return weight_mr;
      case Risk::Low: break;
    }
    return weight_lr;
  }
  // The reward of a step under these weights; Eq. 11's landing reward is not weighed.
  double of(const StepResult& r) const {
    switch (r.part) {
      case RewardPart::End: return r.reward;
      case RewardPart::Poi: return r.reward * visit(r.risk);
      case RewardPart::Col: return r.reward * weight_collision;
      case RewardPart::Pow: break;
    }
    return r.reward * weight_step;
  }
};

// The weights' parameters, for the end of a learner's schema (`Params` derives from RewardWeights).
template <class Params>
std::vector<typename ParameterSchema<Params>::Binding> reward_weight_bindings() {
  constexpr double kMost = 1e6;
  return {
      {"weight_hr", "the learnt reward's weight of an HR visit (multiplies Eq. 13's 2 N_LR)", &Params::weight_hr, 0,
       kMost},
      {"weight_mr", "the learnt reward's weight of an MR visit (multiplies Eq. 13's N_LR)", &Params::weight_mr, 0,
       kMost},
      {"weight_lr", "the learnt reward's weight of an LR visit (multiplies Eq. 13's 0.5)", &Params::weight_lr, 0,
       kMost},
      {"weight_collision", "the learnt reward's weight of a collision (multiplies Eq. 12's -G / M^2)",
       &Params::weight_collision, 0, kMost},
      {"weight_step", "the learnt reward's weight of a step that neither visits nor lands (multiplies Eq. 14)",
       &Params::weight_step, 0, kMost},
  };
}

// The weights among a learner's values (by name, for code shared by several learners).
inline RewardWeights reward_weights(const PlannerValues& values) {
  const auto weight = [&](const char* name) { return std::get<double>(values.value(name)); };
  return {weight("weight_hr"), weight("weight_mr"), weight("weight_lr"), weight("weight_collision"),
          weight("weight_step")};
}

// `bindings` followed by the reward weights'.
template <class Params>
std::vector<typename ParameterSchema<Params>::Binding> with_reward_weights(
    std::vector<typename ParameterSchema<Params>::Binding> bindings) {
  for (auto& b : reward_weight_bindings<Params>()) bindings.push_back(std::move(b));
  return bindings;
}

}  // namespace farlab
