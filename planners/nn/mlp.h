#pragma once

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <string_view>
#include <vector>

#include "sim/random.h"

namespace farlab::nn {

// A batch: one sample per row, row-major so that a sample's features are contiguous and an
// observation is written straight into its row.
using Matrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using Vector = Eigen::VectorXf;

class Mlp;

// What one forward pass keeps for the backward pass: every layer's activations and error
// signals. Kept by the caller and reused, so training allocates nothing per batch once the
// matrices have their size.
class MlpWorkspace {
 private:
  friend class Mlp;
  const Matrix* input_ = nullptr;
  // The input's non-zeros row by row (CSR) when it is sparse enough for the first layer to add
  // up rows of its weights instead of a dense product; empty `row_start_` means dense.
  std::vector<int> row_start_, column_;
  std::vector<float> value_;
  std::vector<Matrix> activations_;  // [l]: output of layer l (ReLU applied but for the last)
  std::vector<Matrix> deltas_;       // [l]: dLoss / d(pre-activation of layer l)
};

// A fully connected network: ReLU after every layer but the last, which is linear. All weights
// and biases live in one flat vector (layer by layer: weights in x out row-major, then biases)
// so that the optimiser, gradient clipping, target copies and files handle one array.
class Mlp {
 public:
  Mlp() = default;
  // Layer widths from the input to the output, at least two; weights are zero until initialize().
  explicit Mlp(std::vector<int> sizes);

  // He-uniform weights (suited to ReLU), zero biases; the last layer scaled by `output_scale`
  // so that the first outputs are small.
  void initialize(Rng& rng, float output_scale = 1.0f);

  const std::vector<int>& sizes() const { return sizes_; }
  int input_size() const { return sizes_.front(); }
  int output_size() const { return sizes_.back(); }
  int layer_count() const { return static_cast<int>(sizes_.size()) - 1; }
  Eigen::Index parameter_count() const { return parameters_.size(); }

  Vector& parameters() { return parameters_; }
  const Vector& parameters() const { return parameters_; }

  // Forward pass over the rows of `input` (input_size() columns). Returns the output rows, which
  // live in `ws`; `input` must outlive the backward pass that uses `ws`. An input with at most a
  // quarter of its entries non-zero (one-hot observation planes) takes a sparse first layer:
  // the same sums, in another order.
  const Matrix& forward(const Matrix& input, MlpWorkspace& ws) const;
  // Backward pass of the last forward through `ws`: given dLoss/dOutput, writes dLoss/dParameters
  // into `gradient` (the layout of parameters(), resized if needed).
  void backward(MlpWorkspace& ws, const Matrix& output_gradient, Vector& gradient) const;

  // The sizes and parameters as JSON; floats survive the round trip through double exactly.
  nlohmann::json to_json() const;
  // Reads what to_json() wrote; throws std::invalid_argument naming `what` and the problem.
  static Mlp from_json(const nlohmann::json& saved, std::string_view what);

 private:
  using WeightMap = Eigen::Map<const Matrix>;
  using BiasMap = Eigen::Map<const Eigen::RowVectorXf>;
  WeightMap weights(int layer) const;
  BiasMap bias(int layer) const;

  std::vector<int> sizes_;
  std::vector<Eigen::Index> offsets_;  // start of each layer's weights; its biases follow them
  Vector parameters_;
};

// A float vector as a JSON array, and back (throws std::invalid_argument naming `what`).
nlohmann::json vector_to_json(const Vector& v);
Vector vector_from_json(const nlohmann::json& j, Eigen::Index size, std::string_view what);

}  // namespace farlab::nn
