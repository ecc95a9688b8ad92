#pragma once

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

#include "sim/random.h"

namespace farlab {

// The generalist's policy: a small fully connected network (ReLU between layers, the last
// linear) that scores each candidate next target from its features (candidate_features.h); a
// softmax over a decision's candidates is the policy. Double precision and a pinned product
// blocking (planners/nn/pinned_blocking.h): the same scores on every machine.
class GeneralistModel {
 public:
  using Rows = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

  // Layer widths from the features to the one score, e.g. {14, 64, 64, 1}; weights zero.
  explicit GeneralistModel(std::vector<int> layers);

  // He-uniform weights, zero biases.
  void initialize(Rng& rng);

  const std::vector<int>& layers() const { return layers_; }
  Eigen::VectorXd& parameters() { return parameters_; }
  const Eigen::VectorXd& parameters() const { return parameters_; }

  // The log-probability of each candidate (one row of features each): a log-softmax of the scores.
  Eigen::VectorXd log_policy(const Rows& features) const;
  // The cross-entropy of choosing row `chosen` among `features`; adds its gradient with respect
  // to parameters() to `gradient` (sized like parameters()).
  double add_gradient(const Rows& features, int chosen, Eigen::VectorXd& gradient) const;

  // What made it (the training's parameters and command), kept in its file.
  nlohmann::json training = nlohmann::json::object();

  // The file (format farlab-generalist/1, docs/generalist.md).
  std::string file_text() const;
  // Writes file_text() to `path` atomically (sim/atomic_write.h).
  void write(const std::filesystem::path& path) const;
  // Reads a model file; throws FileError naming the file, the field and what is wrong.
  static GeneralistModel read(const std::filesystem::path& path);

 private:
  using WeightMap = Eigen::Map<const Rows>;
  WeightMap weights(int layer) const;
  Eigen::Map<const Eigen::RowVectorXd> bias(int layer) const;
  int layer_count() const { return static_cast<int>(layers_.size()) - 1; }
  // Every layer's output for the rows of `features`, ReLU applied but for the last.
  std::vector<Rows> forward(const Rows& features) const;

  std::vector<int> layers_;
  std::vector<Eigen::Index> offsets_;  // start of each layer's weights (in x out, row-major); its biases follow
  Eigen::VectorXd parameters_;
};

// The largest model file read: 10 MB (issue 24).
inline constexpr std::uintmax_t kMaxGeneralistFileBytes = 10'000'000;

// The model shipped with farlab, assets/models/generalist.json in the source tree, read once per
// process; throws FileError as GeneralistModel::read.
const GeneralistModel& shipped_generalist_model();
std::filesystem::path shipped_generalist_model_path();

}  // namespace farlab
