#include "policies/builtin/velocity_estimator.h"

#include <cmath>

namespace locobench::policies::builtin {

const Eigen::Vector3d& VelocityEstimator::Update(const std::array<Eigen::Vector3d, kNumFeet>& p_BF_B,
                                                 const std::array<Eigen::Vector3d, kNumFeet>& v_BF_B,
                                                 const Eigen::Vector3d& w_B,
                                                 const std::array<double, kNumFeet>& stance_weight, double dt_s,
                                                 const std::array<Eigen::Vector3d, kNumFeet>* v_roll_B) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double weight = 0.0;
  for (size_t i = 0; i < kNumFeet; ++i) {
    if (stance_weight[i] < params_.min_weight) continue;
    // Foot-frame velocity in the world: v_B + ω × p + J q̇ = v_roll (the sphere rolls about its contact point).
    const Eigen::Vector3d v_roll = v_roll_B != nullptr ? (*v_roll_B)[i] : Eigen::Vector3d::Zero();
    sum += stance_weight[i] * (v_roll - v_BF_B[i] - w_B.cross(p_BF_B[i]));
    weight += stance_weight[i];
  }
  if (weight <= 0.0) return v_B_;
  const Eigen::Vector3d measured = sum / weight;
  if (!initialised_) {
    v_B_ = measured;
    initialised_ = true;
    return v_B_;
  }
  // Exact discretisation of a first-order low-pass.
  const double alpha = 1.0 - std::exp(-dt_s / params_.time_constant_s);
  v_B_ += alpha * (measured - v_B_);
  return v_B_;
}

}  // namespace locobench::policies::builtin
