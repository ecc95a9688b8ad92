#include "planners/nn/mlp.h"

#include <gtest/gtest.h>

#include <cmath>

#include "planners/nn/adam.h"
#include "planners/nn/gradient_clipping.h"
#include "planners/nn/loss.h"

namespace farlab::nn {
namespace {

Matrix random_matrix(int rows, int cols, Rng& rng) {
  Matrix m(rows, cols);
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j) m(i, j) = static_cast<float>(2 * rng.uniform() - 1);
  return m;
}

// L = sum over the batch of sum_j G_ij * output_ij, so dL/dOutput = G; summed in double.
double weighted_output(const Mlp& mlp, const Matrix& input, const Matrix& g) {
  MlpWorkspace ws;
  const Matrix& out = mlp.forward(input, ws);
  double sum = 0;
  for (int i = 0; i < out.rows(); ++i)
    for (int j = 0; j < out.cols(); ++j) sum += static_cast<double>(g(i, j)) * out(i, j);
  return sum;
}

// A batch like observation planes: a few ones and one fraction per row, the rest zero, so
// that the first layer takes its sparse path.
Matrix sparse_matrix(int rows, int cols, Rng& rng) {
  Matrix m = Matrix::Zero(rows, cols);
  for (int i = 0; i < rows; ++i) {
    m(i, static_cast<int>(rng.below(static_cast<std::uint64_t>(cols)))) = 1.0f;
    m(i, cols - 1) = static_cast<float>(rng.uniform());
  }
  return m;
}

// The network's output computed densely from its documented parameter layout.
Matrix dense_reference(const Mlp& mlp, const Matrix& input) {
  Matrix a = input;
  Eigen::Index at = 0;
  for (int l = 0; l < mlp.layer_count(); ++l) {
    const int in = mlp.sizes()[l], out = mlp.sizes()[l + 1];
    const Eigen::Map<const Matrix> w(mlp.parameters().data() + at, in, out);
    const Eigen::Map<const Eigen::RowVectorXf> b(mlp.parameters().data() + at + Eigen::Index{in} * out, out);
    at += Eigen::Index{in} * out + out;
    Matrix z = a * w;
    z.rowwise() += b;
    a = l + 1 < mlp.layer_count() ? Matrix(z.cwiseMax(0.0f)) : z;
  }
  return a;
}

TEST(Mlp, GradientsMatchFiniteDifferences) {
  Rng rng(7);
  for (const std::vector<int>& sizes :
       {std::vector<int>{6, 5, 4, 3}, std::vector<int>{9, 16, 5}, std::vector<int>{20, 8, 4}}) {
    Mlp mlp(sizes);
    mlp.initialize(rng);
    // Non-zero biases, so that every parameter's derivative is exercised.
    for (Eigen::Index i = 0; i < mlp.parameter_count(); ++i)
      if (mlp.parameters()[i] == 0) mlp.parameters()[i] = static_cast<float>(0.2 * rng.uniform() - 0.1);
    // The last shape gets sparse input rows (the sparse first layer), the others dense ones.
    const Matrix input = sizes.front() == 20 ? sparse_matrix(7, 20, rng) : random_matrix(7, sizes.front(), rng);
    const Matrix g = random_matrix(7, sizes.back(), rng);
    MlpWorkspace ws;
    mlp.forward(input, ws);
    Vector analytic;
    mlp.backward(ws, g, analytic);
    ASSERT_EQ(analytic.size(), mlp.parameter_count());
    int checked = 0;
    for (Eigen::Index i = 0; i < mlp.parameter_count(); ++i) {
      const float keep = mlp.parameters()[i];
      const float h = 1e-3f;
      mlp.parameters()[i] = keep + h;
      const double up = weighted_output(mlp, input, g);
      mlp.parameters()[i] = keep - h;
      const double down = weighted_output(mlp, input, g);
      mlp.parameters()[i] = keep;
      const double numeric = (up - down) / (2.0 * h);
      EXPECT_NEAR(analytic[i], numeric, 2e-3 * std::max(1.0, std::abs(numeric))) << "parameter " << i;
      ++checked;
    }
    EXPECT_EQ(checked, mlp.parameter_count());
  }
}

TEST(Mlp, BatchRowsAreIndependentSamples) {
  Rng rng(3);
  Mlp mlp({4, 8, 2});
  mlp.initialize(rng);
  const Matrix batch = random_matrix(5, 4, rng);
  MlpWorkspace ws;
  const Matrix out = mlp.forward(batch, ws);
  for (int i = 0; i < 5; ++i) {
    const Matrix row = batch.row(i);
    MlpWorkspace one;
    const Matrix& o = mlp.forward(row, one);
    EXPECT_NEAR(o(0, 0), out(i, 0), 1e-6f);
    EXPECT_NEAR(o(0, 1), out(i, 1), 1e-6f);
  }
}

TEST(Mlp, SparseAndDenseInputsGiveTheSameOutputs) {
  Rng rng(13);
  Mlp mlp({40, 16, 16, 5});
  mlp.initialize(rng);
  for (Eigen::Index i = 0; i < mlp.parameter_count(); ++i)
    if (mlp.parameters()[i] == 0) mlp.parameters()[i] = 0.05f;
  for (const Matrix& input : {sparse_matrix(9, 40, rng), random_matrix(9, 40, rng)}) {
    MlpWorkspace ws;
    const Matrix out = mlp.forward(input, ws);
    const Matrix ref = dense_reference(mlp, input);
    for (int i = 0; i < out.rows(); ++i)
      for (int j = 0; j < out.cols(); ++j) EXPECT_NEAR(out(i, j), ref(i, j), 1e-5f);
  }
}

TEST(Mlp, SparseInputFindsEveryNonZeroWhereverItStands) {
  // Non-zeros at each column in turn (the start, the middle and the end of a run of zeros the
  // sparse path skips at once, the last column), among zeros of both signs.
  Rng rng(17);
  Mlp mlp({19, 8, 5});
  mlp.initialize(rng);
  Matrix input = Matrix::Zero(19, 19);
  for (int i = 0; i < 19; ++i) {
    input(i, i) = 0.5f + static_cast<float>(i);
    input(i, (i + 9) % 19) = -0.0f;
  }
  MlpWorkspace ws;
  const Matrix out = mlp.forward(input, ws);
  const Matrix ref = dense_reference(mlp, input);
  for (int i = 0; i < out.rows(); ++i)
    for (int j = 0; j < out.cols(); ++j) EXPECT_NEAR(out(i, j), ref(i, j), 1e-5f) << i;
}

TEST(Mlp, JsonRoundTripIsExact) {
  Rng rng(11);
  Mlp mlp({5, 7, 3});
  mlp.initialize(rng);
  const Mlp back = Mlp::from_json(nlohmann::json::parse(mlp.to_json().dump()), "net");
  EXPECT_EQ(back.sizes(), mlp.sizes());
  EXPECT_TRUE(back.parameters() == mlp.parameters());
  nlohmann::json bad = mlp.to_json();
  bad["parameters"].erase(0);
  EXPECT_THROW(Mlp::from_json(bad, "net"), std::invalid_argument);
  bad = mlp.to_json();
  bad["sizes"] = {5};
  EXPECT_THROW(Mlp::from_json(bad, "net"), std::invalid_argument);
}

TEST(Adam, MatchesHandComputedSteps) {
  // Two parameters, lr 0.1, beta1 0.9, beta2 0.999, eps 1e-8; gradients (0.5, -1), then (-0.3, 2).
  // Step 1: m = (0.05, -0.1), v = (0.00025, 0.001); m_hat = g, v_hat = g^2, so each parameter
  // moves by lr * sign(g): (1, -2) -> (0.9, -1.9).
  // Step 2: m = 0.9 m + 0.1 g = (0.015, 0.11); v = 0.999 v + 0.001 g^2 = (0.00033975, 0.004999);
  // m_hat = m / 0.19, v_hat = v / 0.001999.
  Adam adam(2, {.learning_rate = 0.1f, .beta1 = 0.9f, .beta2 = 0.999f, .epsilon = 1e-8f});
  Vector p(2), g(2);
  p << 1.0f, -2.0f;
  g << 0.5f, -1.0f;
  adam.step(p, g);
  EXPECT_NEAR(p[0], 0.9, 1e-6);
  EXPECT_NEAR(p[1], -1.9, 1e-6);
  g << -0.3f, 2.0f;
  adam.step(p, g);
  const double m0 = 0.015 / 0.19, m1 = 0.11 / 0.19;
  const double v0 = 0.00033975 / 0.001999, v1 = 0.004999 / 0.001999;
  EXPECT_NEAR(p[0], 0.9 - 0.1 * m0 / (std::sqrt(v0) + 1e-8), 1e-5);
  EXPECT_NEAR(p[1], -1.9 - 0.1 * m1 / (std::sqrt(v1) + 1e-8), 1e-5);
  EXPECT_EQ(adam.steps(), 2);
}

TEST(Adam, StateRoundTripsThroughJson) {
  Adam a(3, {}), b(3, {});
  Vector pa = Vector::Ones(3), g(3);
  g << 0.1f, -0.2f, 0.3f;
  a.step(pa, g);
  b.load_json(nlohmann::json::parse(a.to_json().dump()), "adam");
  Vector pb = pa;
  g << -0.4f, 0.5f, 0.0f;
  a.step(pa, g);
  b.step(pb, g);
  EXPECT_TRUE(pa == pb);
  EXPECT_EQ(b.steps(), 2);
  EXPECT_THROW(b.load_json(nlohmann::json{{"steps", 1}}, "adam"), std::invalid_argument);
}

TEST(Loss, HuberIsQuadraticThenLinearAndZeroDeltaIsSquared) {
  EXPECT_FLOAT_EQ(huber_loss(0.5f, 1.0f), 0.125f);
  EXPECT_FLOAT_EQ(huber_loss(3.0f, 1.0f), 2.5f);
  EXPECT_FLOAT_EQ(huber_loss(-3.0f, 1.0f), 2.5f);
  EXPECT_FLOAT_EQ(huber_loss_derivative(0.5f, 1.0f), 0.5f);
  EXPECT_FLOAT_EQ(huber_loss_derivative(3.0f, 1.0f), 1.0f);
  EXPECT_FLOAT_EQ(huber_loss_derivative(-3.0f, 1.0f), -1.0f);
  EXPECT_FLOAT_EQ(huber_loss(3.0f, 0.0f), 9.0f);  // Eq. 18
  EXPECT_FLOAT_EQ(huber_loss_derivative(3.0f, 0.0f), 6.0f);
}

TEST(GradientClipping, ScalesDownToTheNormAndLeavesSmallOnes) {
  Vector g(2);
  g << 3.0f, 4.0f;
  EXPECT_FLOAT_EQ(clip_gradient_norm(g, 1.0f), 5.0f);
  EXPECT_NEAR(g.norm(), 1.0f, 1e-6f);
  EXPECT_NEAR(g[0], 0.6f, 1e-6f);
  g << 0.3f, 0.4f;
  clip_gradient_norm(g, 1.0f);
  EXPECT_FLOAT_EQ(g[1], 0.4f);
  clip_gradient_norm(g, 0.0f);  // 0: no limit
  EXPECT_FLOAT_EQ(g[1], 0.4f);
}

}  // namespace
}  // namespace farlab::nn
