#include "planners/ddqn/double_q_learner.h"

#include <limits>

#include "planners/nn/gradient_clipping.h"
#include "planners/nn/loss.h"

namespace farlab {

std::vector<int> q_network_sizes(const NetworkInput& input, int hidden_layers, int hidden_units) {
  std::vector<int> sizes{input.size()};
  for (int i = 0; i < hidden_layers; ++i) sizes.push_back(hidden_units);
  sizes.push_back(kActionCount);
  return sizes;
}

DoubleQLearner::DoubleQLearner(const NetworkInput& input, const ActionMask& mask, const DdqnParams& p, Rng& rng)
    : input_(&input),
      mask_(&mask),
      huber_delta_(static_cast<float>(p.huber_delta)),
      gradient_clip_(static_cast<float>(p.gradient_clip)),
      online_(q_network_sizes(input, p.hidden_layers, p.hidden_units)),
      replay_(p.memory_capacity, p.per_alpha, p.per_epsilon),
      memory_(static_cast<std::size_t>(p.memory_capacity)),
      keeps_inputs_(input.size() <= kKeptInputSize),
      slots_(static_cast<std::size_t>(p.batch_size)),
      weights_(static_cast<std::size_t>(p.batch_size)) {
  online_.initialize(rng);  // Algorithm 2 line 1
  target_ = online_;        // line 2
  adam_ = nn::Adam(online_.parameter_count(), {.learning_rate = static_cast<float>(p.learning_rate)});
  const int d = input.size();
  obs_.resize(p.batch_size, d);
  next_obs_.resize(p.batch_size, d);
  q_gradient_.resize(p.batch_size, kActionCount);
  one_obs_.resize(1, d);
  if (keeps_inputs_) {
    kept_state_inputs_.resize(p.memory_capacity, d);
    kept_next_inputs_.resize(p.memory_capacity, d);
  }
}

void DoubleQLearner::write_row(nn::Matrix& m, int row, const Field& world, const EpisodeState& s) const {
  input_->write(Present(world, s), std::span<float>(m.data() + row * m.cols(), static_cast<std::size_t>(m.cols())));
}

void DoubleQLearner::remember(const Transition& t) {
  const int slot = replay_.add();
  memory_[static_cast<std::size_t>(slot)] = t;
  if (!keeps_inputs_) return;
  write_row(kept_state_inputs_, slot, *t.world, t.state);
  write_row(kept_next_inputs_, slot, *t.world, t.next);
}

Action DoubleQLearner::best_action(const Field& world, const EpisodeState& state, const float* q) const {
  return best_allowed(q, mask_->bits(Present(world, state)));
}

void DoubleQLearner::q_values(const Field& world, const EpisodeState& state, std::span<float> q) {
  write_row(one_obs_, 0, world, state);
  const nn::Matrix& out = online_.forward(one_obs_, ws_one_);
  for (int a = 0; a < kActionCount; ++a) q[a] = out(0, a);
}

float DoubleQLearner::update(double beta, Rng& rng) {
  const int batch = static_cast<int>(slots_.size());
  replay_.sample(beta, rng, slots_, weights_);  // line 13, Eq. 17
  for (int i = 0; i < batch; ++i) {
    if (keeps_inputs_) {
      obs_.row(i) = kept_state_inputs_.row(slots_[i]);
      next_obs_.row(i) = kept_next_inputs_.row(slots_[i]);
      continue;
    }
    const Transition& t = memory_[static_cast<std::size_t>(slots_[i])];
    write_row(obs_, i, *t.world, t.state);
    write_row(next_obs_, i, *t.world, t.next);
  }
  const nn::Matrix& q_next_online = online_.forward(next_obs_, ws_next_online_);
  const nn::Matrix& q_next_target = target_.forward(next_obs_, ws_next_target_);
  const nn::Matrix& q = online_.forward(obs_, ws_q_);
  q_gradient_.setZero();
  float loss = 0;
  for (int i = 0; i < batch; ++i) {
    const Transition& t = memory_[static_cast<std::size_t>(slots_[i])];
    // Eq. 19: the online network picks a', the target network values it; y = r when terminal (line 15).
    // With n-step transitions r is the discounted sum and the discount gamma^n.
    float y = t.reward;
    if (!t.terminal) {
      const Action a_next = best_action(*t.world, t.next, q_next_online.data() + i * kActionCount);
      y += t.discount * q_next_target(i, static_cast<int>(a_next));
    }
    const int a = static_cast<int>(t.action);
    const float td_error = q(i, a) - y;
    loss += weights_[i] * nn::huber_loss(td_error, huber_delta_);  // Eq. 18 (Huber unless delta is 0)
    q_gradient_(i, a) = weights_[i] * nn::huber_loss_derivative(td_error, huber_delta_) / static_cast<float>(batch);
    replay_.update(slots_[i], td_error);  // Eq. 16
  }
  online_.backward(ws_q_, q_gradient_, gradient_);
  nn::clip_gradient_norm(gradient_, gradient_clip_);
  adam_.step(online_.parameters(), gradient_);  // line 17
  return loss / static_cast<float>(batch);
}

}  // namespace farlab
