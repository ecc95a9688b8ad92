#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "planners/generalist/candidate_features.h"
#include "planners/generalist/generalist_model.h"
#include "sim/file_error.h"

namespace farlab {
namespace {

std::filesystem::path temp_file(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("farlab_generalist_" + std::to_string(::getpid()) + "_" + name);
}

GeneralistModel small_model() {
  GeneralistModel model({kFeatureCount, 6, 5, 1});
  Rng rng(3);
  model.initialize(rng);
  for (Eigen::Index i = 0; i < model.parameters().size(); ++i) model.parameters()[i] += 0.01 * (i % 7);
  model.training = {{"command", "a test"}, {"epochs", 2}};
  return model;
}

GeneralistModel::Rows some_features(int rows) {
  GeneralistModel::Rows f(rows, kFeatureCount);
  Rng rng(5);
  for (int r = 0; r < rows; ++r)
    for (int k = 0; k < kFeatureCount; ++k) f(r, k) = rng.uniform();
  return f;
}

TEST(GeneralistModel, FileRoundTripIsExact) {
  const GeneralistModel model = small_model();
  const std::filesystem::path path = temp_file("round_trip.json");
  model.write(path);
  const GeneralistModel read = GeneralistModel::read(path);
  std::filesystem::remove(path);
  EXPECT_EQ(read.layers(), model.layers());
  EXPECT_EQ(read.parameters(), model.parameters());  // every bit
  EXPECT_EQ(read.training, model.training);
  EXPECT_EQ(read.file_text(), model.file_text());
}

TEST(GeneralistModel, RejectsAFileOfOtherLayersNamingFileAndField) {
  nlohmann::json file = nlohmann::json::parse(small_model().file_text());
  file["layers"] = {kFeatureCount, 6, 5, 2};
  const std::filesystem::path path = temp_file("bad.json");
  std::ofstream(path) << file.dump();
  try {
    GeneralistModel::read(path);
    ADD_FAILURE() << "read a model of two scores";
  } catch (const FileError& e) {
    EXPECT_EQ(std::string(e.what()), path.string() + ": layers[3]: must be 1 (one score), got 2");
  }
  file["layers"] = {kFeatureCount, 6, 5, 1};
  file["parameters"].erase(0);
  std::ofstream(path) << file.dump();
  EXPECT_THROW(GeneralistModel::read(path), FileError);
  std::filesystem::remove(path);
}

// The policy is a softmax: probabilities that add up to 1.
TEST(GeneralistModel, LogPolicyIsASoftmax) {
  const Eigen::VectorXd logp = small_model().log_policy(some_features(5));
  EXPECT_NEAR(logp.array().exp().sum(), 1.0, 1e-12);
}

// The backward pass is the cross-entropy's gradient, checked against central differences.
TEST(GeneralistModel, GradientMatchesFiniteDifferences) {
  GeneralistModel model = small_model();
  const GeneralistModel::Rows features = some_features(4);
  Eigen::VectorXd gradient = Eigen::VectorXd::Zero(model.parameters().size());
  const double loss = model.add_gradient(features, 2, gradient);
  EXPECT_NEAR(loss, -model.log_policy(features)[2], 1e-12);
  Eigen::VectorXd scratch = gradient;
  for (Eigen::Index i = 0; i < model.parameters().size(); ++i) {
    const double h = 1e-6, kept = model.parameters()[i];
    model.parameters()[i] = kept + h;
    const double up = model.add_gradient(features, 2, scratch);
    model.parameters()[i] = kept - h;
    const double down = model.add_gradient(features, 2, scratch);
    model.parameters()[i] = kept;
    EXPECT_NEAR(gradient[i], (up - down) / (2 * h), 1e-6) << i;
  }
}

}  // namespace
}  // namespace farlab
