#include "planners/nn/adam.h"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "sim/portable_math.h"

namespace farlab::nn {

Adam::Adam(Eigen::Index parameter_count, AdamSettings settings)
    : settings_(settings), m_(Vector::Zero(parameter_count)), v_(Vector::Zero(parameter_count)) {}

void Adam::step(Vector& parameters, const Vector& gradient) {
  ++steps_;
  const float b1 = settings_.beta1, b2 = settings_.beta2, lr = settings_.learning_rate, eps = settings_.epsilon;
  // The bias corrections in double: beta^t underflows float precision long before it matters.
  const auto c1 = static_cast<float>(1.0 - portable::pow(static_cast<double>(b1), static_cast<double>(steps_)));
  const auto c2 = static_cast<float>(1.0 - portable::pow(static_cast<double>(b2), static_cast<double>(steps_)));
  // The moments of a weight whose gradient has become 0 (a dead ReLU) decay geometrically into
  // subnormal floats, which are a hundred times slower to compute with; below kTiny they move a
  // weight by less than 1e-22 * lr, so they are flushed to 0.
  constexpr float kTiny = 1e-30f;
  // The moments in one pass instead of four (a tenth of a DDQN training's time went to Adam),
  // per element the same operations in the same order as the vector expressions they replace.
  // The step itself stays an Eigen expression: its vectorised sqrt is not the scalar one, and
  // results must not change.
  float* m = m_.data();
  float* v = v_.data();
  const float* g = gradient.data();
  for (Eigen::Index i = 0; i < m_.size(); ++i) {
    const float mi = b1 * m[i] + (1.0f - b1) * g[i], vi = b2 * v[i] + (1.0f - b2) * (g[i] * g[i]);
    m[i] = std::abs(mi) < kTiny ? 0.0f : mi;
    v[i] = vi < kTiny ? 0.0f : vi;
  }
  parameters.array() -= lr * (m_.array() / c1) / ((v_.array() / c2).sqrt() + eps);
}

nlohmann::json Adam::to_json() const {
  return {{"steps", steps_}, {"m", vector_to_json(m_)}, {"v", vector_to_json(v_)}};
}

void Adam::load_json(const nlohmann::json& saved, std::string_view what) {
  if (!saved.is_object() || !saved.contains("steps") || !saved.at("steps").is_number_integer() ||
      saved.at("steps").get<long>() < 0)
    throw std::invalid_argument(fmt::format("{}: expected an object with steps, m and v", what));
  m_ = vector_from_json(saved.value("m", nlohmann::json()), m_.size(), fmt::format("{}.m", what));
  v_ = vector_from_json(saved.value("v", nlohmann::json()), v_.size(), fmt::format("{}.v", what));
  steps_ = saved.at("steps").get<long>();
}

}  // namespace farlab::nn
