#include "train/adam.h"

#include <algorithm>
#include <cmath>

#include "common/error.h"

namespace locobench::train {

AdamState MakeAdamState(int num_parameters) {
  AdamState state;
  state.m = Eigen::VectorXf::Zero(num_parameters);
  state.v = Eigen::VectorXf::Zero(num_parameters);
  return state;
}

void AdamStep(const Eigen::VectorXf& gradient, double learning_rate, const AdamSettings& settings, AdamState* state,
              Eigen::VectorXf* theta) {
  AdamStep(gradient, learning_rate, settings, state, theta, 0, static_cast<int>(theta->size()));
}

void AdamStep(const Eigen::VectorXf& gradient, double learning_rate, const AdamSettings& settings, AdamState* state,
              Eigen::VectorXf* theta, int begin, int end) {
  LOCO_DEMAND(gradient.size() == theta->size() && state->m.size() == theta->size(), "Adam: sizes differ");
  LOCO_DEMAND(0 <= begin && begin <= end && end <= theta->size(), "Adam: parameter range out of bounds");
  LOCO_DEMAND(!state->segment_begin.empty() && state->segment_begin.size() == state->segment_steps.size() &&
                  state->segment_begin[0] == 0,
              "Adam: bad step-count segments");
  state->steps += 1;
  std::vector<int>& first = state->segment_begin;
  std::vector<std::int64_t>& t = state->segment_steps;
  // Segment boundaries at begin and end, so that every segment is inside the range or outside it.
  for (const int at : {begin, end}) {
    if (at >= theta->size()) continue;
    const auto k = std::upper_bound(first.begin(), first.end(), at) - first.begin() - 1;
    if (first[static_cast<size_t>(k)] == at) continue;
    first.insert(first.begin() + k + 1, at);
    t.insert(t.begin() + k + 1, t[static_cast<size_t>(k)]);
  }
  const float b1 = static_cast<float>(settings.beta1), b2 = static_cast<float>(settings.beta2);
  const float eps = static_cast<float>(settings.epsilon);
  const int n_all = static_cast<int>(theta->size());
  for (size_t k = 0; k < first.size(); ++k) {
    const int from = first[k], to = k + 1 < first.size() ? first[k + 1] : n_all;
    if (from < begin || to > end || from == to) continue;
    const double steps = static_cast<double>(++t[k]);
    const float step = static_cast<float>(learning_rate / (1.0 - std::pow(settings.beta1, steps)));
    const float root_correction2 = static_cast<float>(std::sqrt(1.0 - std::pow(settings.beta2, steps)));
    auto m = state->m.segment(from, to - from), v = state->v.segment(from, to - from);
    const auto g = gradient.segment(from, to - from);
    m = b1 * m + (1.0f - b1) * g;
    v = b2 * v + (1.0f - b2) * g.cwiseAbs2();
    theta->segment(from, to - from).array() -= step * m.array() / (v.array().sqrt() / root_correction2 + eps);
  }
  // Neighbours with the same count merge again (a full step after range steps leaves one segment).
  for (size_t k = first.size() - 1; k > 0; --k) {
    if (t[k] == t[k - 1]) {
      first.erase(first.begin() + static_cast<std::ptrdiff_t>(k));
      t.erase(t.begin() + static_cast<std::ptrdiff_t>(k));
    }
  }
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
