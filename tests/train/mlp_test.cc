#include "train/mlp.h"

#include <gtest/gtest.h>

#include <cmath>

#include "gradient_check.h"

namespace locobench::train {
namespace {

using testing::RandomMatrix;

TEST(MlpTest, LayoutIsTorchLinearRowMajorWeightsThenBias) {
  const Mlp mlp(3, {4}, 2, OutputActivation::kLinear, 10);
  EXPECT_EQ(mlp.num_parameters(), 4 * 3 + 4 + 2 * 4 + 2);
  EXPECT_EQ(mlp.end(), 10 + mlp.num_parameters());
  Eigen::VectorXf theta = Eigen::VectorXf::Zero(mlp.end());
  mlp.W(&theta, 0)(1, 2) = 5.0f;  // row 1, column 2 of the first 4 × 3 weight
  EXPECT_EQ(theta(10 + 1 * 3 + 2), 5.0f);
  mlp.b(&theta, 1)(1) = 7.0f;
  EXPECT_EQ(theta(mlp.end() - 1), 7.0f);
}

TEST(MlpTest, ForwardIsEluHiddenLayersAndTanhOutput) {
  const Mlp mlp(2, {2}, 1, OutputActivation::kTanh, 0);
  Eigen::VectorXf theta = Eigen::VectorXf::Zero(mlp.num_parameters());
  mlp.W(&theta, 0) << 1, 0, 0, 1;
  mlp.b(&theta, 0) << 0, -1;
  mlp.W(&theta, 1) << 1, 2;
  mlp.b(&theta, 1) << 0.5f;
  Eigen::MatrixXf x(2, 2);
  x << 0.3f, -2.0f, 0.4f, 1.5f;  // two samples: (0.3, 0.4) and (−2, 1.5)
  MlpActivations act;
  mlp.Forward(theta, x, &act);
  auto elu = [](double z) { return z < 0 ? std::expm1(z) : z; };
  const double y0 = std::tanh(elu(0.3) + 2.0 * elu(0.4 - 1.0) + 0.5);
  const double y1 = std::tanh(elu(-2.0) + 2.0 * elu(1.5 - 1.0) + 0.5);
  EXPECT_NEAR(act.output()(0, 0), y0, 1e-6);
  EXPECT_NEAR(act.output()(0, 1), y1, 1e-6);
}

TEST(MlpTest, InitialisationIsTorchDefaultBoundAndDeterministic) {
  const Mlp mlp(16, {8}, 4, OutputActivation::kLinear, 0);
  Eigen::VectorXf a = Eigen::VectorXf::Zero(mlp.num_parameters()), b = a;
  Rng r1(3), r2(3);
  mlp.Initialize(&a, &r1, 0.5f);
  mlp.Initialize(&b, &r2, 0.5f);
  EXPECT_EQ(a, b);
  EXPECT_LE(mlp.W(a, 0).cwiseAbs().maxCoeff(), 0.25f);         // 1/√16
  EXPECT_GT(mlp.W(a, 0).cwiseAbs().maxCoeff(), 0.2f);
  EXPECT_LE(mlp.W(a, 1).cwiseAbs().maxCoeff(), 0.5f / std::sqrt(8.0f));  // output gain 0.5
}

void CheckBackward(OutputActivation output) {
  const Mlp mlp(5, {7, 6}, 3, output, 4);  // offset 4: the MLP sits inside a larger vector
  Rng rng(11);
  Eigen::VectorXf theta = Eigen::VectorXf::Zero(mlp.end() + 3);
  mlp.Initialize(&theta, &rng);
  const Eigen::MatrixXf x = RandomMatrix(5, 9, &rng, 2.0);
  const Eigen::MatrixXf c = RandomMatrix(3, 9, &rng, 1.0);  // loss L = Σ c ⊙ y
  auto loss = [&](const Eigen::VectorXf& t) {
    MlpActivations act;
    mlp.Forward(t, x, &act);
    return static_cast<double>(act.output().cwiseProduct(c).sum());
  };
  MlpActivations act;
  mlp.Forward(theta, x, &act);
  Eigen::VectorXf gradient = Eigen::VectorXf::Zero(theta.size());
  Eigen::MatrixXf dx;
  mlp.Backward(theta, act, c, &gradient, &dx);
  EXPECT_EQ(gradient.head(4).norm(), 0.0f);  // outside the MLP's block
  EXPECT_EQ(gradient.tail(3).norm(), 0.0f);
  testing::ExpectGradientMatches(loss, theta, gradient, testing::SpreadIndices(mlp.offset(), mlp.end(), 400));

  // dL/dx by finite differences on the input.
  for (int r = 0; r < 5; ++r) {
    for (int col = 0; col < 9; col += 4) {
      Eigen::MatrixXf xp = x, xm = x;
      xp(r, col) += 1e-2f;
      xm(r, col) -= 1e-2f;
      MlpActivations ap, am;
      mlp.Forward(theta, xp, &ap);
      mlp.Forward(theta, xm, &am);
      const double numeric = (ap.output().cwiseProduct(c).sum() - am.output().cwiseProduct(c).sum()) / 2e-2;
      EXPECT_NEAR(dx(r, col), numeric, 2e-4 + 2e-2 * std::abs(numeric));
    }
  }
}

TEST(MlpTest, BackwardMatchesFiniteDifferencesLinearOutput) { CheckBackward(OutputActivation::kLinear); }
TEST(MlpTest, BackwardMatchesFiniteDifferencesTanhOutput) { CheckBackward(OutputActivation::kTanh); }

TEST(MlpTest, BackwardAccumulatesIntoTheGradient) {
  const Mlp mlp(2, {3}, 1, OutputActivation::kLinear, 0);
  Rng rng(2);
  Eigen::VectorXf theta = Eigen::VectorXf::Zero(mlp.num_parameters());
  mlp.Initialize(&theta, &rng);
  const Eigen::MatrixXf x = RandomMatrix(2, 4, &rng, 1.0);
  MlpActivations act;
  mlp.Forward(theta, x, &act);
  const Eigen::MatrixXf dy = Eigen::MatrixXf::Ones(1, 4);
  Eigen::VectorXf once = Eigen::VectorXf::Zero(theta.size()), twice = once;
  mlp.Backward(theta, act, dy, &once, nullptr);
  mlp.Backward(theta, act, dy, &twice, nullptr);
  mlp.Backward(theta, act, dy, &twice, nullptr);
  EXPECT_TRUE(twice.isApprox(2.0f * once));
}

}  // namespace
}  // namespace locobench::train
