// The diagonal Gaussian policy a ~ N(μ, diag(σ²)), σ = exp(log_std) shared by all states: log-density, its
// derivatives, entropy and KL, per sample (columns of an action × B matrix).
#pragma once

#include <Eigen/Core>

#include "common/random.h"

namespace locobench::train {

// log N(a; μ, σ) summed over the action dimensions, one value per column.
Eigen::VectorXf GaussianLogProb(const Eigen::MatrixXf& actions, const Eigen::MatrixXf& mean,
                                const Eigen::VectorXf& log_std);
// Entropy Σ_i (½ log(2πe) + log σ_i), the same for every state.
double GaussianEntropy(const Eigen::VectorXf& log_std);
// KL(N(μ_old, σ_old) ‖ N(μ, σ)) per column, torch.distributions' formula as rsl_rl uses it (with its 1e-5 in the log).
Eigen::VectorXf GaussianKl(const Eigen::MatrixXf& old_mean, const Eigen::VectorXf& old_log_std,
                           const Eigen::MatrixXf& mean, const Eigen::VectorXf& log_std);
// μ + σ·ε, ε standard normal, drawn column by column from rng.
Eigen::MatrixXf SampleGaussian(const Eigen::MatrixXf& mean, const Eigen::VectorXf& log_std, Rng* rng);

}  // namespace locobench::train
