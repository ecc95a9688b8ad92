#pragma once

#include <nlohmann/json.hpp>

#include <string_view>

#include "planners/nn/mlp.h"

namespace farlab::nn {

// Adam's constants (Kingma and Ba 2015).
struct AdamSettings {
  float learning_rate = 1e-3f;
  float beta1 = 0.9f;
  float beta2 = 0.999f;
  float epsilon = 1e-8f;
};

// The Adam optimiser over one flat parameter vector: bias-corrected first and second moments.
class Adam {
 public:
  Adam() = default;
  Adam(Eigen::Index parameter_count, AdamSettings settings);

  // One descent step: parameters -= lr * m_hat / (sqrt(v_hat) + epsilon).
  void step(Vector& parameters, const Vector& gradient);

  AdamSettings& settings() { return settings_; }
  const AdamSettings& settings() const { return settings_; }
  long steps() const { return steps_; }

  // The moments and step count (not the settings, which the planner's parameters hold).
  nlohmann::json to_json() const;
  void load_json(const nlohmann::json& saved, std::string_view what);

 private:
  AdamSettings settings_;
  Vector m_, v_;
  long steps_ = 0;
};

}  // namespace farlab::nn
