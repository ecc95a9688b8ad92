#include "planners/network_planner.h"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "planners/shaping_potential.h"

namespace farlab {

namespace {

constexpr double kNoReturn = -std::numeric_limits<double>::infinity();

}  // namespace

NetworkPlanner::NetworkPlanner(std::shared_ptr<const Field> field, PlannerValues values, std::uint64_t seed)
    : Planner(std::move(field), std::move(values), seed),
      keep_best_{std::get<bool>(values_.value("keep_best")), std::get<int>(values_.value("eval_interval"))},
      training_fires_(field_, seed, std::get<bool>(values_.value("fresh_fire"))),
      shaping_(std::get<double>(values_.value("shaping"))),
      weights_(reward_weights(values_)),
      rng_(seed),
      mask_(*field_, std::get<bool>(values_.value("mask_actions")), std::get<bool>(values_.value("home_when_done"))),
      input_(*field_, {.planes = std::get<bool>(values_.value("observation_planes")),
                       .distances = std::get<bool>(values_.value("distance_features")),
                       .action_features = std::get<bool>(values_.value("action_features"))}),
      best_return_(kNoReturn),
      one_obs_(1, input_.size()) {}

void NetworkPlanner::write_input(const Present& now, nn::Matrix& m, int row) const {
  input_.write(now, std::span<float>(m.data() + row * m.cols(), static_cast<std::size_t>(m.cols())));
}

double NetworkPlanner::potential(const Present& now) const { return shaping_potential(now, shaping_); }

Action NetworkPlanner::act(const Present& present) const {
  nn::Matrix obs(1, input_.size());
  write_input(present, obs, 0);
  nn::MlpWorkspace ws;
  return best_allowed(policy_.forward(obs, ws).data(), mask_.bits(present));
}

CellOverlay NetworkPlanner::inspect(const EpisodeState& state) const {
  const Field& f = field();
  const int cells = f.cell_count();
  nn::Matrix obs(cells, input_.size());
  std::vector<std::uint8_t> allowed(static_cast<std::size_t>(cells));
  for (int cell = 0; cell < cells; ++cell) {
    EpisodeState there = state;
    there.cell = cell;
    const Present at(f, there);
    write_input(at, obs, cell);
    allowed[cell] = mask_.bits(at);
  }
  nn::MlpWorkspace ws;
  const nn::Matrix& scores = policy_.forward(obs, ws);
  CellOverlay out;
  out.greedy.resize(cells);
  out.value.assign(cells, std::numeric_limits<double>::quiet_NaN());
  for (int cell = 0; cell < cells; ++cell)
    if (!f.blocked(cell)) out.greedy[cell] = best_allowed(scores.data() + cell * kActionCount, allowed[cell]);
  cell_values(obs, scores, out);
  return out;
}

double NetworkPlanner::evaluate_greedy() {
  EpisodeState s = start_episode(field());
  const Present now(field(), s);
  double total = 0;
  while (!s.done()) {
    write_input(now, one_obs_, 0);
    const Action a = best_allowed(trained().forward(one_obs_, ws_one_).data(), mask_.bits(now));
    total += weights_.of(step(field(), s, a));
  }
  if (keep_best_.enabled && total >= best_return_) {
    best_return_ = total;
    policy_ = trained();
  }
  return total;
}

void NetworkPlanner::finish_training(int episodes, bool evaluated_last) {
  if (episodes == 0) return;
  if (!keep_best_.enabled)
    policy_ = trained();
  else if (!evaluated_last)
    evaluate_greedy();
}

nlohmann::json NetworkPlanner::save_with(nlohmann::json own) const {
  own["planner"] = name();
  own["parameters"] = values_.to_json();
  own["episodes"] = episodes_done_;
  own["steps"] = steps_;
  own["best_return"] = std::isfinite(best_return_) ? nlohmann::json(best_return_) : nlohmann::json();
  own["policy"] = policy_.to_json();
  return own;
}

void NetworkPlanner::load_shared(const nlohmann::json& saved) {
  check_saved(saved);
  nn::Mlp policy = nn::Mlp::from_json(saved.at("policy"), fmt::format("{}.policy", name()));
  if (policy.sizes() != trained().sizes())
    throw std::invalid_argument(
        fmt::format("{}: the saved networks do not fit this field and these parameters", name()));
  policy_ = std::move(policy);
  steps_ = saved.at("steps").get<long>();
  const nlohmann::json& best = saved.at("best_return");
  best_return_ = best.is_number() ? best.get<double>() : kNoReturn;
  episodes_done_ = saved.at("episodes").get<int>();
  records_.clear();
}

}  // namespace farlab
