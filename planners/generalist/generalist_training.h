#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <stop_token>
#include <string>
#include <vector>

#include "planners/generalist/generalist_model.h"
#include "sim/field.h"

namespace farlab {

// How a generalist is trained from nothing (docs/generalist.md): imitation of the exact oracle
// on fields it draws itself.
struct GeneralistTraining {
  int fields = 2000;        // training fields drawn
  std::uint64_t seed = 1;   // the fields' draws, the initial weights and the sample order
  int epochs = 30;          // passes over the samples
  int hidden = 64;          // width of each hidden layer
  int hidden_layers = 2;
  double learning_rate = 1e-3;  // Adam's
  int batch = 64;               // samples per Adam step
  int exact_limit = 18;         // fields whose oracle would search more candidates than this are left out
};

// Training fields are drawn with field seeds from here up, far from the evaluation's 1..50.
inline constexpr std::uint64_t kFirstTrainingFieldSeed = 1'000'000;

// The next training field of a training's draw from `rng`: a square of side 6 to 12, 4 to 24
// PoIs (at most a third of the cells), fires and obstacles at the Table IV presets' densities
// (half as many fires as PoIs, a quarter as many obstacles, none in a third of the fields).
Scenario training_scenario(Rng& rng);

// One decision of the oracle's route: the candidates' features and the row it chose.
struct ImitationSample {
  GeneralistModel::Rows features;
  int chosen = 0;
};

// The samples of a static field along the oracle's exact route (RouteProblem, exact_route: the
// most PoIs that land, then the fewest steps): at each PoI choice and at the last, home, the
// decision's candidates (candidates()) and the oracle's; decisions with one candidate teach
// nothing and are left out. None when the oracle would search more than `exact_limit` candidates.
std::vector<ImitationSample> imitation_samples(const Field& field, int exact_limit);

// Where training stands, for a progress bar.
struct GeneralistProgress {
  std::string phase;  // "fields" (the oracle's routes) or "epochs"
  long done = 0;
  long total = 0;
  double loss = 0;  // the last epoch's mean cross-entropy (epochs)
};

// Trains a model from nothing: draws `fields` fields, imitates the oracle on each (softmax
// cross-entropy, Adam, one thread, the samples in an order drawn from the seed), and keeps in
// model.training the parameters, `command` and the curve per epoch (loss, agreement with the
// oracle). The same training gives the same model on every machine. None if stopped.
std::optional<GeneralistModel> train_generalist(const GeneralistTraining& training, const std::string& command,
                                                const std::function<void(const GeneralistProgress&)>& progress,
                                                std::stop_token stop);

}  // namespace farlab
