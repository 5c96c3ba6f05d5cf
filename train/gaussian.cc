#include "train/gaussian.h"

#include <cmath>
#include <numbers>

namespace locobench::train {
namespace {
constexpr double kHalfLog2Pi = 0.91893853320467274178;  // ½ log 2π
}

Eigen::VectorXf GaussianLogProb(const Eigen::MatrixXf& actions, const Eigen::MatrixXf& mean,
                                const Eigen::VectorXf& log_std) {
  const Eigen::ArrayXf inv_std = (-log_std.array()).exp();
  const Eigen::ArrayXXf z = (actions - mean).array().colwise() * inv_std;
  const float constant = static_cast<float>(log_std.sum() + kHalfLog2Pi * static_cast<double>(log_std.size()));
  return (-0.5f * z.square().colwise().sum() - constant).matrix().transpose();
}

double GaussianEntropy(const Eigen::VectorXf& log_std) {
  return static_cast<double>(log_std.size()) * (0.5 + kHalfLog2Pi) + static_cast<double>(log_std.sum());
}

Eigen::VectorXf GaussianKl(const Eigen::MatrixXf& old_mean, const Eigen::VectorXf& old_log_std,
                           const Eigen::MatrixXf& mean, const Eigen::VectorXf& log_std) {
  const Eigen::ArrayXf std = log_std.array().exp(), old_std = old_log_std.array().exp();
  const Eigen::ArrayXf log_term = (std / old_std + 1e-5f).log();
  const Eigen::ArrayXXf quadratic =
      ((old_mean - mean).array().square().colwise() + old_std.square()).colwise() / (2.0f * std.square());
  return ((quadratic.colwise() + log_term) - 0.5f).colwise().sum().matrix().transpose();
}

Eigen::MatrixXf SampleGaussian(const Eigen::MatrixXf& mean, const Eigen::VectorXf& log_std, Rng* rng) {
  Eigen::MatrixXf out(mean.rows(), mean.cols());
  for (Eigen::Index c = 0; c < mean.cols(); ++c) {
    for (Eigen::Index r = 0; r < mean.rows(); ++r) {
      out(r, c) = mean(r, c) + std::exp(log_std(r)) * static_cast<float>(rng->Normal());
    }
  }
  return out;
}

}  // namespace locobench::train
