#include "train/adam.h"

#include <cmath>

#include "common/error.h"

namespace locobench::train {

AdamState MakeAdamState(int num_parameters) {
  return {Eigen::VectorXf::Zero(num_parameters), Eigen::VectorXf::Zero(num_parameters), 0};
}

void AdamStep(const Eigen::VectorXf& gradient, double learning_rate, const AdamSettings& settings, AdamState* state,
              Eigen::VectorXf* theta) {
  AdamStep(gradient, learning_rate, settings, state, theta, 0, static_cast<int>(theta->size()));
}

void AdamStep(const Eigen::VectorXf& gradient, double learning_rate, const AdamSettings& settings, AdamState* state,
              Eigen::VectorXf* theta, int begin, int end) {
  LOCO_DEMAND(gradient.size() == theta->size() && state->m.size() == theta->size(), "Adam: sizes differ");
  LOCO_DEMAND(0 <= begin && begin <= end && end <= theta->size(), "Adam: parameter range out of bounds");
  state->steps += 1;
  const double t = static_cast<double>(state->steps);
  const float b1 = static_cast<float>(settings.beta1), b2 = static_cast<float>(settings.beta2);
  const float step = static_cast<float>(learning_rate / (1.0 - std::pow(settings.beta1, t)));
  const float root_correction2 = static_cast<float>(std::sqrt(1.0 - std::pow(settings.beta2, t)));
  const float eps = static_cast<float>(settings.epsilon);
  const int n = end - begin;
  auto m = state->m.segment(begin, n), v = state->v.segment(begin, n);
  const auto g = gradient.segment(begin, n);
  m = b1 * m + (1.0f - b1) * g;
  v = b2 * v + (1.0f - b2) * g.cwiseAbs2();
  theta->segment(begin, n).array() -= step * m.array() / (v.array().sqrt() / root_correction2 + eps);
}

double ClipGradientNorm(Eigen::VectorXf* gradient, int begin, int end, double max_norm) {
  LOCO_DEMAND(0 <= begin && begin <= end && end <= gradient->size(), "gradient range out of bounds");
  auto part = gradient->segment(begin, end - begin);
  const double norm = std::sqrt(part.cast<double>().squaredNorm());
  const double coefficient = max_norm / (norm + 1e-6);
  if (coefficient < 1.0) part *= static_cast<float>(coefficient);
  return norm;
}

}  // namespace locobench::train
