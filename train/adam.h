// Adam as torch.optim.Adam computes it (β 0.9 / 0.999, ε 1e-8, no weight decay; the learning rate is passed per step
// because PPO adapts it), and torch.nn.utils.clip_grad_norm_.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace locobench::train {

struct AdamState {
  Eigen::VectorXf m, v;    // first and second moments, one per parameter
  std::int64_t steps = 0;  // AdamStep calls
  // t of each parameter, for the bias corrections. torch counts steps per parameter and skips a parameter without a
  // gradient, so a group first trained late (the critic after DAgger, the actor after a critic fit) starts at t = 1;
  // one shared t would make its first steps up to ~6× the learning rate. A step covers a range, so the counts are
  // piecewise constant: [segment_begin[k], segment_begin[k + 1]) (the last to the end) has segment_steps[k].
  std::vector<int> segment_begin{0};
  std::vector<std::int64_t> segment_steps{0};
};

struct AdamSettings {
  double beta1 = 0.9, beta2 = 0.999, epsilon = 1e-8;
};

AdamState MakeAdamState(int num_parameters);

// θ ← θ − lr·m̂/(√v̂ + ε), in torch's form: step = lr/(1 − β1^t), denominator √v/√(1 − β2^t) + ε, t the
// parameter's own step count.
void AdamStep(const Eigen::VectorXf& gradient, double learning_rate, const AdamSettings& settings, AdamState* state,
              Eigen::VectorXf* theta);

// The same step for the parameters [begin, end) only: their moments and values; the others and their moments stay
// as they are (an optimiser built on that group alone). Without it a parameter whose gradient is zero still moves
// while its first moment from an earlier phase decays.
void AdamStep(const Eigen::VectorXf& gradient, double learning_rate, const AdamSettings& settings, AdamState* state,
              Eigen::VectorXf* theta, int begin, int end);

// Scales gradient[begin, end) so that its 2-norm is at most max_norm (coefficient max_norm/(norm + 1e-6), applied
// only when below 1, as torch does); returns the norm before clipping.
double ClipGradientNorm(Eigen::VectorXf* gradient, int begin, int end, double max_norm);

}  // namespace locobench::train
