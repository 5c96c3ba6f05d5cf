#include "train/gae.h"

#include <cmath>

#include "common/error.h"

namespace locobench::train {

GaeResult ComputeGae(const Eigen::VectorXf& rewards, const Eigen::VectorXf& values, const Eigen::VectorXf& dones,
                     const Eigen::VectorXf& last_values, int num_envs, double gamma, double lambda) {
  const Eigen::Index n = rewards.size();
  LOCO_DEMAND(num_envs > 0 && n % num_envs == 0 && values.size() == n && dones.size() == n &&
                  last_values.size() == num_envs,
              "GAE: rollout arrays disagree in size");
  const int steps = static_cast<int>(n / num_envs);
  GaeResult out{Eigen::VectorXf(n), Eigen::VectorXf(n)};
  const float g = static_cast<float>(gamma), gl = static_cast<float>(gamma * lambda);
  for (int e = 0; e < num_envs; ++e) {
    float advantage = 0.0f;
    for (int t = steps - 1; t >= 0; --t) {
      const Eigen::Index i = static_cast<Eigen::Index>(t) * num_envs + e;
      const float next_value = t == steps - 1 ? last_values(e) : values(i + num_envs);
      const float not_done = 1.0f - dones(i);
      const float delta = rewards(i) + not_done * g * next_value - values(i);
      advantage = delta + not_done * gl * advantage;
      out.returns(i) = advantage + values(i);
    }
  }
  out.advantages = out.returns - values;
  return out;
}

void NormalizeAdvantages(Eigen::VectorXf* advantages) {
  const Eigen::Index n = advantages->size();
  LOCO_DEMAND(n > 1, "advantage normalisation needs two samples");
  const double mean = advantages->cast<double>().mean();
  const double variance = (advantages->cast<double>().array() - mean).square().sum() / static_cast<double>(n - 1);
  const float scale = static_cast<float>(1.0 / (std::sqrt(variance) + 1e-8));
  advantages->array() = (advantages->array() - static_cast<float>(mean)) * scale;
}

}  // namespace locobench::train
