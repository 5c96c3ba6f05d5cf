#include "policies/builtin/swing_trajectory.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace locobench::policies::builtin {

double MinimumJerk(double tau) {
  const double t = std::clamp(tau, 0.0, 1.0);
  return t * t * t * (10.0 + t * (-15.0 + 6.0 * t));
}

double MinimumJerkDerivative(double tau) {
  const double t = std::clamp(tau, 0.0, 1.0);
  return 30.0 * t * t * (1.0 - t) * (1.0 - t);
}

Eigen::Vector3d SwingPosition(const Eigen::Vector3d& p_start, const Eigen::Vector3d& p_end, double swing_height_m,
                              double tau) {
  const double t = std::clamp(tau, 0.0, 1.0);
  Eigen::Vector3d p = p_start + (p_end - p_start) * MinimumJerk(t);
  p.z() += swing_height_m * 0.5 * (1.0 - std::cos(2.0 * std::numbers::pi * t));
  return p;
}

Eigen::Vector3d SwingVelocity(const Eigen::Vector3d& p_start, const Eigen::Vector3d& p_end, double swing_height_m,
                              double tau) {
  const double t = std::clamp(tau, 0.0, 1.0);
  Eigen::Vector3d v = (p_end - p_start) * MinimumJerkDerivative(t);
  v.z() += swing_height_m * std::numbers::pi * std::sin(2.0 * std::numbers::pi * t);
  return v;
}

}  // namespace locobench::policies::builtin
