#include "planners/generalist/generalist_model.h"

#include <fmt/format.h>

#include <cmath>
#include <system_error>

#include "planners/generalist/candidate_features.h"
#include "planners/nn/pinned_blocking.h"
#include "sim/atomic_write.h"
#include "sim/file_error.h"
#include "sim/json_reader.h"
#include "sim/portable_math.h"

namespace farlab {

namespace {

constexpr std::string_view kFormat = "farlab-generalist/1";
constexpr int kMaxLayers = 8;
constexpr int kMaxWidth = 1024;

}  // namespace

GeneralistModel::GeneralistModel(std::vector<int> layers) : layers_(std::move(layers)) {
  nn::pin_product_blocking();
  Eigen::Index size = 0;
  for (int l = 0; l < layer_count(); ++l) {
    offsets_.push_back(size);
    size += static_cast<Eigen::Index>(layers_[l] + 1) * layers_[l + 1];
  }
  parameters_ = Eigen::VectorXd::Zero(size);
}

void GeneralistModel::initialize(Rng& rng) {
  parameters_.setZero();
  for (int l = 0; l < layer_count(); ++l) {
    const double limit = std::sqrt(6.0 / layers_[l]);
    const Eigen::Index count = static_cast<Eigen::Index>(layers_[l]) * layers_[l + 1];
    for (Eigen::Index i = 0; i < count; ++i) parameters_[offsets_[l] + i] = (2 * rng.uniform() - 1) * limit;
  }
}

GeneralistModel::WeightMap GeneralistModel::weights(int layer) const {
  return WeightMap(parameters_.data() + offsets_[layer], layers_[layer], layers_[layer + 1]);
}

Eigen::Map<const Eigen::RowVectorXd> GeneralistModel::bias(int layer) const {
  return {parameters_.data() + offsets_[layer] + static_cast<Eigen::Index>(layers_[layer]) * layers_[layer + 1],
          layers_[layer + 1]};
}

std::vector<GeneralistModel::Rows> GeneralistModel::forward(const Rows& features) const {
  std::vector<Rows> out(static_cast<std::size_t>(layer_count()));
  const Rows* in = &features;
  for (int l = 0; l < layer_count(); ++l) {
    Rows& a = out[l];
    a.noalias() = *in * weights(l);
    a.rowwise() += bias(l);
    if (l + 1 < layer_count()) a = a.cwiseMax(0.0);
    in = &a;
  }
  return out;
}

namespace {

// The log-softmax of a column of scores, shifted by its largest for range; exp and log of
// sim/portable_math.h, the same bits on every machine.
Eigen::VectorXd log_softmax(const Eigen::VectorXd& scores) {
  const double top = scores.maxCoeff();
  double sum = 0;
  for (Eigen::Index i = 0; i < scores.size(); ++i) sum += portable::exp(scores[i] - top);
  return scores.array() - (top + portable::log(sum));
}

}  // namespace

Eigen::VectorXd GeneralistModel::log_policy(const Rows& features) const {
  return log_softmax(forward(features).back().col(0));
}

double GeneralistModel::add_gradient(const Rows& features, int chosen, Eigen::VectorXd& gradient) const {
  const std::vector<Rows> a = forward(features);
  const Eigen::VectorXd logp = log_softmax(a.back().col(0));
  // d(-log p_chosen) / d score = p - onehot(chosen).
  Rows delta(logp.size(), 1);
  for (Eigen::Index i = 0; i < logp.size(); ++i) delta(i, 0) = portable::exp(logp[i]);
  delta(chosen, 0) -= 1;
  for (int l = layer_count() - 1; l >= 0; --l) {
    const Rows& in = l == 0 ? features : a[l - 1];
    const Eigen::Index in_size = layers_[l], out_size = layers_[l + 1];
    Eigen::Map<Rows> dw(gradient.data() + offsets_[l], in_size, out_size);
    Eigen::Map<Eigen::RowVectorXd> db(gradient.data() + offsets_[l] + in_size * out_size, out_size);
    dw.noalias() += in.transpose() * delta;
    db += delta.colwise().sum();
    if (l == 0) break;
    Rows back = delta * weights(l).transpose();
    delta = back.cwiseProduct((a[l - 1].array() > 0).cast<double>().matrix());
  }
  return -logp[chosen];
}

std::string GeneralistModel::file_text() const {
  nlohmann::ordered_json file;
  file["format"] = kFormat;
  file["features"] = feature_names();
  file["layers"] = layers_;
  file["training"] = training;
  file["parameters"] = std::vector<double>(parameters_.data(), parameters_.data() + parameters_.size());
  return file.dump() + "\n";
}

void GeneralistModel::write(const std::filesystem::path& path) const { write_file_atomically(path, file_text()); }

GeneralistModel GeneralistModel::read(const std::filesystem::path& path) {
  const std::string source = path.string();
  std::error_code ec;
  if (const std::uintmax_t bytes = std::filesystem::file_size(path, ec); !ec && bytes > kMaxGeneralistFileBytes)
    throw FileError(source, "", fmt::format("is {} bytes, more than the {} a model file may have", bytes,
                                            kMaxGeneralistFileBytes));
  const nlohmann::json saved = parse_json_text(read_file_bytes(path), source);
  const JsonField root(saved, source);
  root.require_format(kFormat);
  root.reject_unknown_members({"format", "features", "layers", "training", "parameters"},
                              "is not part of a generalist model file");
  const JsonField features = root.member("features");
  if (features.array_size() != feature_names().size())
    features.fail(fmt::format("must name the {} features of this farlab, got {}", feature_names().size(),
                              features.array_size()));
  for (std::size_t i = 0; i < feature_names().size(); ++i)
    if (features.element(i).as_string() != feature_names()[i])
      features.element(i).fail(fmt::format("must be \"{}\" (the features of this farlab, in order)",
                                           feature_names()[i]));
  const JsonField layers = root.member("layers");
  const std::size_t layer_count = layers.array_size();
  if (layer_count < 2 || layer_count > kMaxLayers)
    layers.fail(fmt::format("must hold 2 to {} widths, got {}", kMaxLayers, layer_count));
  std::vector<int> widths;
  for (std::size_t l = 0; l < layer_count; ++l) {
    const int w = layers.element(l).as_int();
    if (w < 1 || w > kMaxWidth) layers.element(l).fail(fmt::format("must be 1 to {}, got {}", kMaxWidth, w));
    widths.push_back(w);
  }
  if (widths.front() != kFeatureCount)
    layers.element(0).fail(fmt::format("must be {}, the feature count, got {}", kFeatureCount, widths.front()));
  if (widths.back() != 1) layers.element(layer_count - 1).fail(fmt::format("must be 1 (one score), got {}", widths.back()));
  const JsonField training = root.member("training");
  if (!training.json().is_object()) training.fail("must be an object");
  GeneralistModel model(std::move(widths));
  model.training = training.json();
  const JsonField parameters = root.member("parameters");
  const std::size_t count = parameters.array_size();
  if (static_cast<Eigen::Index>(count) != model.parameters_.size())
    parameters.fail(fmt::format("must hold {} numbers for these layers, got {}", model.parameters_.size(), count));
  for (std::size_t i = 0; i < count; ++i) model.parameters_[static_cast<Eigen::Index>(i)] = parameters.element(i).as_number();
  return model;
}

std::filesystem::path shipped_generalist_model_path() {
  return std::filesystem::path(FARLAB_ASSET_DIR) / "models" / "generalist.json";
}

const GeneralistModel& shipped_generalist_model() {
  static const GeneralistModel model = GeneralistModel::read(shipped_generalist_model_path());
  return model;
}

}  // namespace farlab
