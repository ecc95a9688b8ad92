#include "planners/generalist/generalist_training.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <stdexcept>

#include "planners/generalist/candidate_features.h"
#include "planners/oracle/exact_route.h"
#include "sim/generation.h"
#include "sim/portable_math.h"

namespace farlab {

Scenario training_scenario(Rng& rng) {
  GenerationRequest r;
  r.width = r.height = 6 + static_cast<int>(rng.below(7));
  const int pois = 4 + static_cast<int>(rng.below(21));
  r.counts.pois = std::min(pois, r.width * r.height / 3);
  r.counts.fires = r.counts.pois / 2;
  r.counts.obstacles = rng.below(3) == 0 ? 0 : r.counts.pois / 4;
  r.seed = kFirstTrainingFieldSeed + rng.below(std::uint64_t{1} << 40);
  return generate_scenario(r);
}

std::vector<ImitationSample> imitation_samples(const Field& field, int exact_limit) {
  const RouteProblem problem(field);
  if (static_cast<int>(problem.candidates.size()) > exact_limit) return {};
  const Route route = exact_route(problem, false);
  std::vector<int> choices;
  for (int node : route.order) choices.push_back(problem.candidates[node - 1]);
  choices.push_back(-1);

  const EpisodeState start = start_episode(field);
  const Present present(field, start);
  const PresentPaths paths(present);
  Decision decision = Decision::of(present);
  std::vector<ImitationSample> samples;
  for (int poi : choices) {
    const Candidates options = candidates(paths, decision);
    const auto at = std::find(options.pois.begin(), options.pois.end(), poi);
    // The oracle's distances and battery are the candidates': a choice not among them would be a
    // bug, not a sample.
    if (at == options.pois.end()) throw std::logic_error("generalist: the oracle's route leaves the candidates");
    const int row = static_cast<int>(at - options.pois.begin());
    if (options.size() > 1) samples.push_back({options.features, row});
    decision = after(paths, decision, options, row);
  }
  return samples;
}

namespace {

// Adam (Kingma and Ba 2015) in double over one flat vector.
struct Adam {
  explicit Adam(Eigen::Index size, double learning_rate)
      : m(Eigen::VectorXd::Zero(size)), v(Eigen::VectorXd::Zero(size)), lr(learning_rate) {}
  void step(Eigen::VectorXd& parameters, const Eigen::VectorXd& gradient) {
    ++t;
    const double c1 = 1 - portable::pow(kBeta1, static_cast<double>(t));
    const double c2 = 1 - portable::pow(kBeta2, static_cast<double>(t));
    for (Eigen::Index i = 0; i < parameters.size(); ++i) {
      m[i] = kBeta1 * m[i] + (1 - kBeta1) * gradient[i];
      v[i] = kBeta2 * v[i] + (1 - kBeta2) * gradient[i] * gradient[i];
      parameters[i] -= lr * (m[i] / c1) / (std::sqrt(v[i] / c2) + kEpsilon);
    }
  }
  static constexpr double kBeta1 = 0.9, kBeta2 = 0.999, kEpsilon = 1e-8;
  Eigen::VectorXd m, v;
  double lr;
  long t = 0;
};

}  // namespace

std::optional<GeneralistModel> train_generalist(const GeneralistTraining& training, const std::string& command,
                                                const std::function<void(const GeneralistProgress&)>& progress,
                                                std::stop_token stop) {
  const auto report = [&](GeneralistProgress p) {
    if (progress) progress(p);
  };
  Rng rng(training.seed);
  std::vector<ImitationSample> samples;
  int imitated = 0;
  for (int i = 0; i < training.fields; ++i) {
    if (stop.stop_requested()) return std::nullopt;
    const Field field(training_scenario(rng));
    std::vector<ImitationSample> more = imitation_samples(field, training.exact_limit);
    if (!more.empty()) ++imitated;
    std::move(more.begin(), more.end(), std::back_inserter(samples));
    report({"fields", i + 1, training.fields, 0});
  }

  std::vector<int> layers = {kFeatureCount};
  for (int l = 0; l < training.hidden_layers; ++l) layers.push_back(training.hidden);
  layers.push_back(1);
  GeneralistModel model(layers);
  model.initialize(rng);
  Adam adam(model.parameters().size(), training.learning_rate);
  Eigen::VectorXd gradient(model.parameters().size());
  std::vector<int> order(samples.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = static_cast<int>(k);
  nlohmann::json curve = nlohmann::json::array();
  for (int epoch = 1; epoch <= training.epochs; ++epoch) {
    for (std::size_t k = order.size(); k > 1; --k) std::swap(order[k - 1], order[rng.below(k)]);
    double loss = 0;
    long agreed = 0;
    for (std::size_t first = 0; first < order.size(); first += static_cast<std::size_t>(training.batch)) {
      if (stop.stop_requested()) return std::nullopt;
      const std::size_t last = std::min(order.size(), first + static_cast<std::size_t>(training.batch));
      gradient.setZero();
      for (std::size_t k = first; k < last; ++k) {
        const ImitationSample& s = samples[static_cast<std::size_t>(order[k])];
        Eigen::Index best = 0;
        model.log_policy(s.features).maxCoeff(&best);
        if (best == s.chosen) ++agreed;
        loss += model.add_gradient(s.features, s.chosen, gradient);
      }
      gradient /= static_cast<double>(last - first);
      adam.step(model.parameters(), gradient);
    }
    const double mean_loss = samples.empty() ? 0.0 : loss / static_cast<double>(samples.size());
    curve.push_back({{"epoch", epoch},
                     {"loss", mean_loss},
                     {"agreement", samples.empty() ? 0.0 : static_cast<double>(agreed) / static_cast<double>(samples.size())}});
    report({"epochs", epoch, training.epochs, mean_loss});
  }
  model.training = {{"method", "imitation of the exact oracle (best): softmax cross-entropy, Adam"},
                    {"command", command},
                    {"fields", training.fields},
                    {"fields_imitated", imitated},
                    {"samples", samples.size()},
                    {"seed", training.seed},
                    {"first_field_seed", kFirstTrainingFieldSeed},
                    {"epochs", training.epochs},
                    {"hidden", training.hidden},
                    {"hidden_layers", training.hidden_layers},
                    {"learning_rate", training.learning_rate},
                    {"batch", training.batch},
                    {"exact_limit", training.exact_limit},
                    {"curve", curve}};
  return model;
}

}  // namespace farlab
