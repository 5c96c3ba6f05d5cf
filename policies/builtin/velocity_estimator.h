// Base-velocity estimate from what a real robot measures: joint encoders (q, q̇), the gyro (ω_B) and the IMU attitude
// (roll and pitch, from the projected gravity). Leg odometry: a foot that stands still on the ground moves in the base
// frame at v_BF_B = −(v_B + ω_B × p_BF_B), so every stance foot gives one measurement v_B = −(J_F q̇ + ω_B × p_BF_B).
// The measurements are averaged with the stance weights (the gait's desired contact: Ask1 has no foot sensors) and
// low-pass filtered (first order, time constant τ), which removes the touchdown/lift-off transients.
//
// Feet are spheres that roll: the contact point stands still, the foot frame (the sphere's centre) moves at
// ω_calf × r·ẑ. The caller passes that rolling velocity per foot (v_roll_B); ignoring it biases the estimate by
// ~r·(calf pitch rate), 5–10 % of the speed on Go1.
//
// Privileged mode (TrotParams::privileged) bypasses this with the simulator's true v_B.
#pragma once

#include <Eigen/Geometry>
#include <array>

#include "policies/gait_clock.h"

namespace locobench::policies::builtin {

struct VelocityEstimatorParams {
  double time_constant_s = 0.04;  // τ of the low-pass filter [s]
  double min_weight = 0.5;        // a foot counts as standing when its stance weight is at least this
};

class VelocityEstimator {
 public:
  explicit VelocityEstimator(const VelocityEstimatorParams& params = {}) : params_(params) {}

  void Reset() {
    v_B_ = Eigen::Vector3d::Zero();
    initialised_ = false;
  }

  // One update. p_BF_B and v_BF_B (= J q̇) are the foot positions and velocities relative to the base, in B; w_B is the
  // gyro; v_roll_B the feet's rolling velocities (optional). Returns the filtered v_B [m/s]; keeps the previous estimate when no foot stands.
  const Eigen::Vector3d& Update(const std::array<Eigen::Vector3d, kNumFeet>& p_BF_B,
                                const std::array<Eigen::Vector3d, kNumFeet>& v_BF_B, const Eigen::Vector3d& w_B,
                                const std::array<double, kNumFeet>& stance_weight, double dt_s,
                                const std::array<Eigen::Vector3d, kNumFeet>* v_roll_B = nullptr);

  const Eigen::Vector3d& v_B() const { return v_B_; }

 private:
  VelocityEstimatorParams params_;
  Eigen::Vector3d v_B_ = Eigen::Vector3d::Zero();
  bool initialised_ = false;
};

}  // namespace locobench::policies::builtin
