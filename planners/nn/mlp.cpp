#include "planners/nn/mlp.h"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <stdexcept>

#include "planners/nn/pinned_blocking.h"

namespace farlab::nn {

Mlp::Mlp(std::vector<int> sizes) : sizes_(std::move(sizes)) {
  pin_product_blocking();
  if (sizes_.size() < 2) throw std::invalid_argument("Mlp: needs an input and an output size");
  Eigen::Index at = 0;
  for (int l = 0; l < layer_count(); ++l) {
    if (sizes_[l] <= 0 || sizes_[l + 1] <= 0) throw std::invalid_argument("Mlp: layer sizes must be positive");
    offsets_.push_back(at);
    at += Eigen::Index{sizes_[l]} * sizes_[l + 1] + sizes_[l + 1];
  }
  parameters_ = Vector::Zero(at);
}

void Mlp::initialize(Rng& rng, float output_scale) {
  parameters_.setZero();
  for (int l = 0; l < layer_count(); ++l) {
    // He et al. 2015: variance 2 / fan_in keeps ReLU activations at a steady scale.
    const double limit = std::sqrt(6.0 / sizes_[l]) * (l + 1 == layer_count() ? output_scale : 1.0f);
    const Eigen::Index n = Eigen::Index{sizes_[l]} * sizes_[l + 1];
    for (Eigen::Index i = 0; i < n; ++i)
      parameters_[offsets_[l] + i] = static_cast<float>((2.0 * rng.uniform() - 1.0) * limit);
  }
}

Mlp::WeightMap Mlp::weights(int layer) const {
  return WeightMap(parameters_.data() + offsets_[layer], sizes_[layer], sizes_[layer + 1]);
}

Mlp::BiasMap Mlp::bias(int layer) const {
  return BiasMap(parameters_.data() + offsets_[layer] + Eigen::Index{sizes_[layer]} * sizes_[layer + 1],
                 sizes_[layer + 1]);
}

namespace {

constexpr int kZeroRun = 8;

// Whether the kZeroRun floats at `x` are all +0 or -0 (what == 0.0f says): their bits but the signs are 0.
bool all_zero(const float* x) {
  std::array<std::uint64_t, kZeroRun / 2> words;
  std::memcpy(words.data(), x, sizeof words);
  std::uint64_t bits = 0;
  for (std::uint64_t w : words) bits |= w;
  return (bits & 0x7fffffff7fffffffULL) == 0;
}

// Records the non-zeros of `input` in `ws` if they are at most a quarter of it; else clears.
void find_sparse_input(const Matrix& input, std::vector<int>& row_start, std::vector<int>& column,
                       std::vector<float>& value) {
  row_start.clear();
  column.clear();
  value.clear();
  const Eigen::Index limit = input.size() / 4, cols = input.cols();
  for (Eigen::Index i = 0; i < input.rows(); ++i) {
    row_start.push_back(static_cast<int>(column.size()));
    const float* x = input.data() + i * cols;
    for (Eigen::Index j = 0; j < cols; ++j) {
      // Most inputs are 0: a run of them is skipped at once.
      if (j + kZeroRun <= cols && all_zero(x + j)) {
        j += kZeroRun - 1;
        continue;
      }
      const float v = x[j];
      if (v == 0.0f) continue;
      if (static_cast<Eigen::Index>(column.size()) >= limit) {
        row_start.clear();  // too dense: the dense product is faster
        return;
      }
      column.push_back(static_cast<int>(j));
      value.push_back(v);
    }
  }
  row_start.push_back(static_cast<int>(column.size()));
}

}  // namespace

const Matrix& Mlp::forward(const Matrix& input, MlpWorkspace& ws) const {
  const int layers = layer_count();
  ws.input_ = &input;
  ws.activations_.resize(layers);
  find_sparse_input(input, ws.row_start_, ws.column_, ws.value_);
  const Matrix* in = &input;
  for (int l = 0; l < layers; ++l) {
    Matrix& out = ws.activations_[l];
    if (l == 0 && !ws.row_start_.empty()) {
      // Sparse input: each output row is the bias plus the weight rows its non-zeros pick.
      const WeightMap w = weights(0);
      out.resize(input.rows(), sizes_[1]);
      out.rowwise() = bias(0);
      for (Eigen::Index i = 0; i < input.rows(); ++i)
        for (int k = ws.row_start_[i]; k < ws.row_start_[i + 1]; ++k) out.row(i) += ws.value_[k] * w.row(ws.column_[k]);
    } else {
      out.noalias() = *in * weights(l);  // resizes only when the batch size changes
      out.rowwise() += bias(l);
    }
    if (l + 1 < layers) out = out.cwiseMax(0.0f);
    in = &out;
  }
  return ws.activations_.back();
}

void Mlp::backward(MlpWorkspace& ws, const Matrix& output_gradient, Vector& gradient) const {
  const int layers = layer_count();
  gradient.resize(parameters_.size());
  ws.deltas_.resize(layers);
  ws.deltas_[layers - 1] = output_gradient;  // the last layer is linear
  for (int l = layers - 1; l >= 0; --l) {
    const Matrix& in = l == 0 ? *ws.input_ : ws.activations_[l - 1];
    const Matrix& delta = ws.deltas_[l];
    Eigen::Map<Matrix> grad_w(gradient.data() + offsets_[l], sizes_[l], sizes_[l + 1]);
    Eigen::Map<Eigen::RowVectorXf> grad_b(gradient.data() + offsets_[l] + Eigen::Index{sizes_[l]} * sizes_[l + 1],
                                          sizes_[l + 1]);
    if (l == 0 && !ws.row_start_.empty()) {
      grad_w.setZero();  // input^T delta, scattered: only the rows of non-zero inputs get a share
      for (Eigen::Index i = 0; i < delta.rows(); ++i)
        for (int k = ws.row_start_[i]; k < ws.row_start_[i + 1]; ++k)
          grad_w.row(ws.column_[k]) += ws.value_[k] * delta.row(i);
    } else {
      grad_w.noalias() = in.transpose() * delta;
    }
    grad_b = delta.colwise().sum();
    if (l > 0) {
      Matrix& below = ws.deltas_[l - 1];
      below.noalias() = delta * weights(l).transpose();
      // ReLU passes the error only where it was active.
      below.array() *= (ws.activations_[l - 1].array() > 0.0f).cast<float>();
    }
  }
}

nlohmann::json vector_to_json(const Vector& v) {
  nlohmann::json out = nlohmann::json::array();
  out.get_ref<nlohmann::json::array_t&>().reserve(v.size());
  for (float x : v) out.push_back(x);
  return out;
}

Vector vector_from_json(const nlohmann::json& j, Eigen::Index size, std::string_view what) {
  if (!j.is_array() || static_cast<Eigen::Index>(j.size()) != size)
    throw std::invalid_argument(fmt::format("{}: expected an array of {} numbers", what, size));
  Vector v(size);
  for (Eigen::Index i = 0; i < size; ++i) {
    const nlohmann::json& x = j[static_cast<std::size_t>(i)];
    if (!x.is_number() || !std::isfinite(x.get<double>()))
      throw std::invalid_argument(fmt::format("{}[{}]: not a finite number", what, i));
    v[i] = x.get<float>();
  }
  return v;
}

nlohmann::json Mlp::to_json() const { return {{"sizes", sizes_}, {"parameters", vector_to_json(parameters_)}}; }

Mlp Mlp::from_json(const nlohmann::json& saved, std::string_view what) {
  if (!saved.is_object() || !saved.contains("sizes") || !saved.contains("parameters"))
    throw std::invalid_argument(fmt::format("{}: expected an object with sizes and parameters", what));
  std::vector<int> sizes;
  try {
    sizes = saved.at("sizes").get<std::vector<int>>();
  } catch (const nlohmann::json::exception&) {
    throw std::invalid_argument(fmt::format("{}.sizes: expected an array of integers", what));
  }
  for (int s : sizes)
    if (s <= 0 || s > 1 << 20) throw std::invalid_argument(fmt::format("{}.sizes: {} is not a layer width", what, s));
  if (sizes.size() < 2) throw std::invalid_argument(fmt::format("{}.sizes: needs at least two", what));
  Mlp mlp(std::move(sizes));
  mlp.parameters_ = vector_from_json(saved.at("parameters"), mlp.parameter_count(), fmt::format("{}.parameters", what));
  return mlp;
}

}  // namespace farlab::nn
